#!/usr/bin/env bash
# Speed against the peer, like for like (docs/benchmarks.md): glmark2's `shading=phong` on bunny.obj,
# which compiles its lights and material into the shader as constants, against shadebench's `pixel`
# under --specialize constant (the same folding), with the `uniform` path's ratio beside it.
#  1. glmark2's coverage at the size is measured, never assumed: it runs in a window under an Xvfb whose
#     framebuffer is a file (-fbdir, XWD format), captured four times mid-run (the bunny turns); covered =
#     not the black clear colour; the mean of the captures.
#  2. shadebench frames the bunny at least as large (params.view_distance, refined until its scored
#     frame covers at least glmark2's share).
#  3. Each shadebench path's draw path is fixed once by a probe before the timed rounds (--draw then
#     names it), so every round times one path, not the faster of two.
#  4. Rounds alternate glmark2, constant and uniform back to back (the machine changes speed for
#     seconds at a time); the verdict is the median of per-round ratios.
# Usage: scripts/bench_glmark2.sh [SIZE (800x600)] [LIGHTS (1)] [ROUNDS (7)] [SECONDS_PER_RUN (3)] [BUILD_DIR]
set -euo pipefail
size=${1:-800x600}
lights=${2:-1}
rounds=${3:-7}
seconds=${4:-3}
build=${5:-build}
sb="$build/shadebench"
width=${size%x*}
height=${size#*x}
[ -x "$sb" ] || { echo "bench_glmark2: $sb not built (run the README's test command first)" >&2; exit 2; }
command -v glmark2 >/dev/null || { echo "bench_glmark2: glmark2 missing (scripts/setup.sh installs glmark2-x11)" >&2; exit 2; }
command -v Xvfb >/dev/null || { echo "bench_glmark2: Xvfb missing (apt-get install xvfb)" >&2; exit 2; }
model=/usr/share/glmark2/models/bunny.obj
tmp=$(mktemp -d)
xvfb_pid=
trap '[ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null; rm -rf "$tmp"' EXIT
bench="shading:shading=phong:model=bunny:num-lights=$lights"

median() { sort -g | awk '{a[NR]=$1} END {if (NR%2) print a[(NR+1)/2]; else print (a[NR/2]+a[NR/2+1])/2}'; }
csv_field() {  # csv_field FILE COLUMN: the first row's
  /usr/bin/python3 -c 'import csv, sys; print(next(csv.DictReader(open(sys.argv[1])))[sys.argv[2]])' "$@"
}

# 1. glmark2's coverage.
mkdir -p "$tmp/fb"
display=:$((90 + RANDOM % 100))
Xvfb "$display" -screen 0 "${width}x${height}x24" -fbdir "$tmp/fb" -nolisten tcp >/dev/null 2>&1 &
xvfb_pid=$!
sleep 1
DISPLAY=$display timeout 60 glmark2 --size "$size" -b "$bench:duration=5" >"$tmp/capture.txt" 2>&1 &
glmark_pid=$!
sleep 2
for c in 1 2 3 4; do
  cp "$tmp/fb/Xvfb_screen0" "$tmp/capture-$c.xwd"
  sleep 0.6
done
wait "$glmark_pid" || true
kill "$xvfb_pid" 2>/dev/null || true
xvfb_pid=
glmark_cov=$(/usr/bin/python3 - "$width" "$height" "$tmp"/capture-*.xwd <<'PY'
import struct, sys
w, h = int(sys.argv[1]), int(sys.argv[2])
shares = []
for path in sys.argv[3:]:
    data = open(path, "rb").read()
    f = struct.unpack(">25I", data[:100])  # XWD header: header_size, ..., bits_per_pixel (11), bytes_per_line (12), ncolors (19)
    if f[4] != w or f[5] != h or f[11] != 32:
        sys.exit(f"capture is {f[4]}x{f[5]} at {f[11]} bits per pixel, expected {w}x{h} at 32")
    start, line = f[0] + 12 * f[19], f[12]
    covered = 0
    for y in range(h):
        row = data[start + y * line:start + y * line + 4 * w]
        covered += sum(1 for x in range(0, 4 * w, 4) if row[x] | row[x + 1] | row[x + 2])
    shares.append(covered / (w * h))
print(f"glmark2 coverage per capture: {' '.join(f'{100 * s:.2f}%' for s in shares)}", file=sys.stderr)
print(sum(shares) / len(shares))
PY
)
awk -v c="$glmark_cov" 'BEGIN {if (c <= 0.01) {print "bench_glmark2: the capture shows no model (coverage " c ")" > "/dev/stderr"; exit 1}}'

# 2. Frame the bunny at least as large: coverage goes as 1/k^2 with the view distance k.
k=1.0
for attempt in 1 2 3 4 5; do
  printf '{"name": "bunny", "generator": "mesh", "params": {"file": "%s", "view_distance": %s}, "global_ambient": [0.05, 0.05, 0.05], "lights": {"seed": 1}}\n' \
    "$model" "$k" >"$tmp/bunny.json"
  rm -rf "$tmp/frame"
  "$sb" run --scene "$tmp/bunny.json" --variants pixel --lights "$lights" --size "$size" --frames 1 --min-time 0 --rounds 1 \
    --no-timing --ref-cache none --quiet --out "$tmp/frame" >/dev/null
  cov=$(csv_field "$tmp/frame/results.csv" coverage)
  if awk -v c="$cov" -v g="$glmark_cov" 'BEGIN {exit !(c >= g)}'; then break; fi
  k=$(awk -v k="$k" -v c="$cov" -v g="$glmark_cov" 'BEGIN {printf "%.4f", k * sqrt(c / g) * 0.99}')
done
awk -v c="$cov" -v g="$glmark_cov" 'BEGIN {if (c < g) {print "bench_glmark2: could not frame the bunny as large as glmark2 does" > "/dev/stderr"; exit 1}}'

# 3. Each path's draw path, fixed once: arrays and elements alternated in 3 pairs of fresh processes,
# the lower median wins (one short probe picked differently from run to run where they are close).
declare -A draw
for path in constant uniform; do
  for p in 1 2 3; do
    for d in arrays elements; do
      "$sb" run --scene "$tmp/bunny.json" --variants pixel --lights "$lights" --size "$size" --frames 30 --min-time 1 --rounds 1 \
        --specialize "$path" --draw "$d" --no-error --quiet --out "$tmp/probe-$path-$d-$p" >/dev/null
      csv_field "$tmp/probe-$path-$d-$p/results.csv" frame_ms_median >>"$tmp/probe-$path-$d"
    done
  done
  pa=$(median <"$tmp/probe-$path-arrays")
  pe=$(median <"$tmp/probe-$path-elements")
  draw[$path]=$(awk -v a="$pa" -v e="$pe" 'BEGIN {print (a <= e) ? "arrays" : "elements"}')
  echo "draw path probe, $path: arrays $pa ms, elements $pe ms: ${draw[$path]}"
done

# 4. The rounds.
for r in $(seq 1 "$rounds"); do
  xvfb-run -a glmark2 --off-screen --size "$size" -b "$bench:duration=$seconds" >"$tmp/g$r.txt" 2>&1 || true
  g=$(grep -o 'FrameTime: [0-9.]* ms' "$tmp/g$r.txt" | awk '{print $2}' | tail -n1)
  [ -n "$g" ] || { echo "bench_glmark2: glmark2 printed no FrameTime:" >&2; cat "$tmp/g$r.txt" >&2; exit 1; }
  echo "$g" >>"$tmp/glmark2"
  line="round $r: glmark2 ${g} ms"
  for path in constant uniform; do
    "$sb" run --scene "$tmp/bunny.json" --variants pixel --lights "$lights" --size "$size" --rounds 1 --min-time "$seconds" \
      --frames 100 --specialize "$path" --draw "${draw[$path]}" --no-error --quiet --out "$tmp/sb-$path-$r" >/dev/null
    m=$(csv_field "$tmp/sb-$path-$r/results.csv" frame_ms_median)
    echo "$m" >>"$tmp/sb-$path"
    awk -v m="$m" -v g="$g" 'BEGIN {print m / g}' >>"$tmp/ratio-$path"
    line="$line, $path ${m} ms ($(tail -n1 "$tmp/ratio-$path"))"
  done
  echo "$line"
done

echo
echo "renderer: $("$sb" info | sed -n 's/^renderer: *//p')"
echo "size $size, $lights light(s); glmark2 $bench: median $(median <"$tmp/glmark2") ms over $rounds rounds of ${seconds} s"
awk -v g="$glmark_cov" -v c="$cov" -v k="$k" 'BEGIN {printf "coverage: glmark2 %.2f%% (measured), shadebench %.2f%% (view_distance %s)\n", 100 * g, 100 * c, k}'
for path in constant uniform; do
  echo "shadebench pixel --specialize $path (draw ${draw[$path]}): median $(median <"$tmp/sb-$path") ms"
done
awk -v c="$(median <"$tmp/ratio-constant")" -v u="$(median <"$tmp/ratio-uniform")" 'BEGIN {
  printf "ratio shadebench constant / glmark2 phong (median of paired rounds): %.3f (target <= 1.0)\n", c
  printf "ratio shadebench uniform / glmark2 phong: %.3f\n", u }'
