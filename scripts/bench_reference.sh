#!/usr/bin/env bash
# Speed of the reference renderer and the image metrics (issue targets on a 2-core machine): the
# reference at 1280x720 with 8 lights at 1 spp (<= 1 s) and 4x4 (<= 10 s), a cached reference (its load
# only), SSIM (<= 50 ms) and FLIP (<= 0.5 s) at 1280x720, and the quick preset with errors (<= 90 s).
# Usage: scripts/bench_reference.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build}
sb="$build/shadebench"
[ -x "$sb" ] || { echo "bench_reference: $sb not built (run the README's test command first)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
field() {  # field CSV CASE_PREFIX COLUMN
  /usr/bin/python3 - "$@" <<'PY'
import csv, sys
for row in csv.DictReader(open(sys.argv[1])):
    if row["case"].startswith(sys.argv[2]):
        print(row[sys.argv[3]]); break
PY
}
common="--variants pixel --triangles 1e4 --lights 8 --size 1280x720 --no-timing --quiet"
for spp in 1 4; do
  "$sb" run $common --ref-spp "$spp" --ref-cache "$tmp/cache" --out "$tmp/spp$spp" >/dev/null
  echo "reference 1280x720, 8 lights, ${spp}x${spp} spp: $(field "$tmp/spp$spp/results.csv" spheres reference_ms) ms (rendered)"
done
"$sb" run $common --ref-spp 1 --ref-cache "$tmp/cache" --out "$tmp/cached" >/dev/null
echo "reference 1280x720, 8 lights, 1 spp, from the cache: $(field "$tmp/cached/results.csv" spheres reference_ms) ms" \
  "(reference_cached=$(field "$tmp/cached/results.csv" spheres reference_cached))"
img="$tmp/spp1/images/spheres-t10000-l8-pixel-1280x720"
for k in 1 2 3; do "$sb" diff "$img.ref.exr" "$img.exr" | grep time_ms; done | sed 's/^/metrics at 1280x720: /'
start=$(date +%s.%N)
"$sb" run --preset quick --ref-cache "$tmp/qcache" --quiet --out "$tmp/quick" >/dev/null
end=$(date +%s.%N)
awk -v s="$start" -v e="$end" 'BEGIN {printf "quick preset with errors (cold reference cache): %.1f s wall\n", e - s}'
