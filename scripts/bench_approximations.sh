#!/usr/bin/env bash
# The lecture's approximations, each against its exact sibling (docs/benchmarks.md, Approximations):
# `--variants approximations` on the case named for each fault (docs/design.md, Approximations), at
# 640x360, indexed draws for every variant (so that a ratio compares shading, not draw paths), PROCESSES
# fresh processes of 4 interleaved rounds of 4 frames a case: the time ratio's interval needs at least 6.
#   spheres       1e3 and 1e5 triangles, 8 seeded lights (Phong, matched Phong, flat, lecture; 1e3: no renormalisation)
#   backlit       1e5 (the ungated specular), ground-close 1e3 (interpolated distance) and 1e5 (infinite viewer)
# Then one markdown table per case and the report (OUT/*/report.html, with the sibling heatmaps).
# Usage: scripts/bench_approximations.sh [OUT_DIR] [PROCESSES (default 12)]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-$(mktemp -d /tmp/bench-approximations-XXXXXX)}
processes=${2:-12}
bin=build/shadebench
mkdir -p "$out"
timing=(--variants approximations --size 640x360 --draw elements --frames 4 --min-time 0 --rounds 4 --warmup 2
        --processes "$processes" --quiet --ref-cache "$out/cache/reference")
"$bin" run --scene spheres --lights 8 --triangles 1e3,1e5 "${timing[@]}" --out "$out/spheres" >/dev/null
"$bin" run --scene backlit,ground-close --triangles 1e3,1e5 "${timing[@]}" --out "$out/faults" >/dev/null
for run in spheres faults; do /usr/bin/python3 scripts/report.py "$out/$run" >/dev/null; done

/usr/bin/python3 - "$out" <<'PY'
import csv, os, sys
out = sys.argv[1]
rows = []
for run in ("spheres", "faults"):
    rows += list(csv.DictReader(open(os.path.join(out, run, "results.csv"))))
by_id = {r["case"]: r for r in rows}
f = lambda r, c: float(r[c]) if r.get(c) not in (None, "") else None  # noqa: E731
g = lambda v, spec: "" if v is None else format(v, spec)  # noqa: E731
minus = lambda a, b: None if a is None or b is None else a - b  # noqa: E731
configs = sorted({(r["scene"], int(r["triangles"]), r["lights"]) for r in rows}, key=lambda k: (k[0], k[1]))
for scene, tri, lights in configs:
    case = [r for r in rows if (r["scene"], int(r["triangles"]), r["lights"]) == (scene, tri, lights)]
    print(f"\n{scene}, {tri} triangles, {lights} lights, 640x360 ({case[0]['processes_measured']} processes)\n")
    print("| variant | sibling | median frame ms (wall) | time ratio [95%] | interior PSNR | PSNR lost | FLIP lost | differ | error grew |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in case:
        if r["status"] != "ok":
            print(f"| {r['variant']} | | {r['status']}: {r['note']} | | | | | | |")
            continue
        s = by_id.get(r.get("sibling_case", ""))
        ms, p = f(r, "frame_ms_median"), f(r, "interior_psnr_db")
        if s is None or s["status"] != "ok":
            print(f"| {r['variant']} | {s['variant'] + ' (' + s['status'] + ')' if s else ''} | {g(ms, '.2f')} | | {g(p, '.1f')} | | | | |")
            continue
        ratio, lo, hi = f(r, "sibling_time_ratio"), f(r, "sibling_time_ratio_lo"), f(r, "sibling_time_ratio_hi")
        interval = g(ratio, ".3f") + (f" [{lo:.3f}, {hi:.3f}]" if lo is not None else "")
        share = lambda c: "" if f(r, c) is None else f"{100 * f(r, c):.1f}%"  # noqa: E731
        print(f"| {r['variant']} | {s['variant']} | {g(ms, '.2f')} | {interval} | {g(p, '.1f')} | "
              f"{g(minus(f(s, 'interior_psnr_db'), p), '.1f')} | {g(minus(f(r, 'flip_mean'), f(s, 'flip_mean')), '.4f')} | "
              f"{share('sibling_differ_share')} | {share('sibling_error_grew_share')} |")
print(f"\nreports: {out}/spheres/report.html {out}/faults/report.html")
PY
