#!/usr/bin/env bash
# The light axis is one program: `pixel` on spheres at 1e4 triangles, 640x360, the default path, over
# 1, 2, 4, 8, 9, 16, 32 and 64 lights, in fresh processes (the cases interleaved within each), then each
# step's cost per added light against the average from 1 to 64 (docs/benchmarks.md; the target: no step
# above 1.5x). Usage: scripts/bench_light_steps.sh [PROCESSES (default 5)] [OUT_DIR] [run options...]
set -euo pipefail
cd "$(dirname "$0")/.."
processes=${1:-5}
out=${2:-$(mktemp -d /tmp/bench-light-steps-XXXXXX)}
shift $(($# < 2 ? $# : 2))
rm -rf "$out"
build/shadebench run --scene spheres --variants pixel --triangles 1e4 --lights 1,2,4,8,9,16,32,64 --size 640x360 --frames 20 \
  --min-time 0.3 --rounds 3 --processes "$processes" --no-error --draw arrays --quiet --out "$out" "$@" >/dev/null
/usr/bin/python3 - "$out" <<'PY'
import csv, statistics, sys
from collections import defaultdict
out = sys.argv[1]
rows = {r["case"]: r for r in csv.DictReader(open(f"{out}/results.csv"))}
per = defaultdict(lambda: defaultdict(list))  # case -> process -> frame ms
for f in csv.DictReader(open(f"{out}/frames.csv")):
    per[f["case"]][f["process"]].append(float(f["ms"]))
def median_ms(case, p=None):
    if p is None:
        return statistics.median(statistics.median(v) for v in per[case].values())
    return statistics.median(per[case][p])
cases = sorted(rows, key=lambda c: int(rows[c]["lights"]))
lights = [int(rows[c]["lights"]) for c in cases]
path = {rows[c]["specialization"] for c in cases}
ms = [median_ms(c) for c in cases]
avg = (ms[-1] - ms[0]) / (lights[-1] - lights[0])
print(f"pixel, spheres 1e4, 640x360, specialization {','.join(sorted(path))}: median of {len(per[cases[0]])} process medians")
print(f"average per added light from {lights[0]} to {lights[-1]}: {avg:.3f} ms")
print("| step | frame ms | per added light | / average | worst process |")
print("|---|---|---|---|---|")
worst = 0.0
for i in range(1, len(cases)):
    step = (ms[i] - ms[i - 1]) / (lights[i] - lights[i - 1])
    # The same step within each process alone (the machine's speed changes between processes).
    within = []
    for p in per[cases[i]]:
        a = (median_ms(cases[-1], p) - median_ms(cases[0], p)) / (lights[-1] - lights[0])
        within.append((median_ms(cases[i], p) - median_ms(cases[i - 1], p)) / (lights[i] - lights[i - 1]) / a)
    worst = max(worst, step / avg)
    print(f"| {lights[i-1]} -> {lights[i]} | {ms[i-1]:.2f} -> {ms[i]:.2f} | {step:.3f} ms | {step / avg:.2f} | {max(within):.2f} |")
print(f"largest step / average: {worst:.2f} (target <= 1.5)")
print(f"folder: {out}")
PY
