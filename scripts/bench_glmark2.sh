#!/usr/bin/env bash
# Speed against the peer: glmark2's phong shading of bunny.obj and shadebench's `pixel` variant on the
# same mesh at 800x600 with 1 light, in alternating rounds. This machine switches between speed states
# (docs/machine.md), so each round is a pair measured back to
# back, and the verdict is the median of the per-round ratios, not a ratio of medians.
# Both draw paths of shadebench are measured, since llvmpipe's indexed draws may be slower.
# Usage: scripts/bench_glmark2.sh [ROUNDS] [SECONDS_PER_RUN] [BUILD_DIR]
set -euo pipefail
rounds=${1:-7}
seconds=${2:-3}
build=${3:-build}
sb="$build/shadebench"
[ -x "$sb" ] || { echo "bench_glmark2: $sb not built (run the README's test command first)" >&2; exit 2; }
command -v glmark2 >/dev/null || { echo "bench_glmark2: glmark2 missing (scripts/setup.sh installs glmark2-x11)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

median() { sort -g | awk '{a[NR]=$1} END {if (NR%2) print a[(NR+1)/2]; else print (a[NR/2]+a[NR/2+1])/2}'; }
csv_field() {  # csv_field FILE CASE_PREFIX COLUMN
  /usr/bin/python3 - "$@" <<'PY'
import csv, sys
path, prefix, col = sys.argv[1:4]
for row in csv.DictReader(open(path)):
    if row["case"].startswith(prefix):
        print(row[col]); break
PY
}

for r in $(seq 1 "$rounds"); do
  xvfb-run -a glmark2 --off-screen --size 800x600 -b shading:shading=phong:model=bunny:duration="$seconds" >"$tmp/g$r.txt" 2>&1 || true
  g=$(grep -o 'FrameTime: [0-9.]* ms' "$tmp/g$r.txt" | awk '{print $2}' | tail -n1)
  [ -n "$g" ] || { echo "bench_glmark2: glmark2 printed no FrameTime:" >&2; cat "$tmp/g$r.txt" >&2; exit 1; }
  echo "$g" >>"$tmp/glmark2"
  for path in arrays elements; do
    "$sb" run --scene bunny --variants pixel --lights 1 --size 800x600 --rounds 1 --min-time "$seconds" --frames 100 \
      --draw "$path" --no-error --quiet --out "$tmp/sb-$path-$r" >/dev/null
    m=$(csv_field "$tmp/sb-$path-$r/results.csv" bunny frame_ms_median)
    echo "$m" >>"$tmp/sb-$path"
    awk -v m="$m" -v g="$g" 'BEGIN {print m / g}' >>"$tmp/ratio-$path"
    echo "round $r: glmark2 ${g} ms, shadebench pixel ($path) ${m} ms, ratio $(tail -n1 "$tmp/ratio-$path")"
  done
done
# Coverage from a scored frame (the timed runs above skip it).
"$sb" run --scene bunny --variants pixel --lights 1 --size 800x600 --rounds 1 --frames 1 --min-time 0 --no-timing \
  --quiet --out "$tmp/cov" >/dev/null
cov=$(csv_field "$tmp/cov/results.csv" bunny coverage)

g=$(median <"$tmp/glmark2")
a=$(median <"$tmp/sb-arrays")
e=$(median <"$tmp/sb-elements")
ra=$(median <"$tmp/ratio-arrays")
re=$(median <"$tmp/ratio-elements")
best=arrays; rb=$ra
if awk "BEGIN{exit !($re < $ra)}"; then best=elements; rb=$re; fi
echo
echo "renderer: $("$sb" info | sed -n 's/^renderer: *//p')"
echo "glmark2 shading=phong bunny 800x600:        median ${g} ms over $rounds rounds of ${seconds} s"
echo "shadebench pixel, bunny, 1 light, arrays:   median ${a} ms, median per-round ratio ${ra}"
echo "shadebench pixel, bunny, 1 light, elements: median ${e} ms, median per-round ratio ${re}"
echo "faster draw path here: $best"
awk -v r="$rb" -v c="$cov" -v p="$best" 'BEGIN {
  printf "ratio shadebench(%s)/glmark2 (median of paired rounds): %.3f (target <= 1.0)\n", p, r
  printf "shadebench bunny covers %.1f%% of the frame (glmark2: about 17%%)\n", 100 * c }'
