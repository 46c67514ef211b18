#!/usr/bin/env bash
# The trap guards' price (docs/benchmarks.md): interleaved fresh processes of an older binary, this one
# with --guards auto and this one with --guards all, in rotation, then each case's median frame time
# (and process CPU time) against the older binary's, paired process by process.
# Usage: scripts/bench_guards.sh OLD_BINARY [PAIRS (default 8)] [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
old=${1:?usage: bench_guards.sh OLD_BINARY [PAIRS] [OUT_DIR]}
pairs=${2:-8}
out=${3:-$(mktemp -d /tmp/bench-guards-XXXXXX)}
args=(run --scene spheres --variants simple,vertex,pixel --triangles 1e4,1e5 --lights 1,8 --size 640x360
      --frames 30 --min-time 0.3 --rounds 3 --no-error --quiet --draw arrays)
names=(old auto all)
for k in $(seq 1 "$pairs"); do
  for j in 0 1 2; do
    i=$(( (j + k) % 3 ))
    case ${names[$i]} in
      old) "$old" "${args[@]}" --out "$out/old-$k" ;;
      auto) build/shadebench "${args[@]}" --out "$out/auto-$k" ;;
      all) build/shadebench "${args[@]}" --guards all --out "$out/all-$k" ;;
    esac >/dev/null
  done
done
/usr/bin/python3 - "$out" "$pairs" <<'PY'
import csv, math, statistics, sys
out, k = sys.argv[1], int(sys.argv[2])
def wall(d):
    return {r["case"]: float(r["frame_ms_median"]) for r in csv.DictReader(open(f"{d}/results.csv"))}
data = {b: [wall(f"{out}/{b}-{i}") for i in range(1, k + 1)] for b in ("old", "auto", "all")}
print(f"median frame time against OLD: geometric mean over {k} process pairs [min, max], pairs slower")
for case in sorted(data["old"][0]):
    line = f"{case:36s} {statistics.median(d[case] for d in data['old']):6.2f} ms"
    for b in ("auto", "all"):
        r = [data[b][i][case] / data["old"][i][case] for i in range(k)]
        line += f"  {b} {math.exp(sum(map(math.log, r)) / k):.3f} [{min(r):.2f}, {max(r):.2f}] {sum(x > 1 for x in r)}/{k}"
    print(line)
print(f"folders: {out}")
PY
