#!/usr/bin/env bash
# What a process pays before its first case, and what the tests cost (docs/benchmarks.md, "What a
# process pays before its first case"): loading each image library (dlopen in 5 fresh processes each,
# interleaved), a one-case run (hyperfine, 10 runs), and the test suite (ctest -j2, each from a fresh
# shared run folder: 3 times from an empty Mesa shader cache, as on a new machine, then 3 times warm).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh >/dev/null
lib=/usr/lib/x86_64-linux-gnu
libs=(build/libshadebench_oiio.so "$lib/libOpenEXR-3_1.so.30" "$lib/libpng16.so.16")
echo "dlopen, ms (5 fresh processes each, interleaved):"
declare -A times
for round in 1 2 3 4 5; do
  for so in "${libs[@]}"; do
    ms=$(/usr/bin/python3 -c 'import ctypes, sys, time
t = time.perf_counter(); ctypes.CDLL(sys.argv[1], mode=ctypes.RTLD_LOCAL); print("%.1f" % ((time.perf_counter() - t) * 1e3))' "$so")
    times[$so]="${times[$so]:-} $ms"
  done
done
for so in "${libs[@]}"; do echo "  $(basename "$so"):${times[$so]}"; done
out=$(mktemp -d)
echo "a one-case run (spheres 1e3, pixel, 64x36, scored, untimed):"
hyperfine --style basic --warmup 1 --runs 10 --prepare "rm -rf $out/run" \
  "build/shadebench run --scene spheres --triangles 1e3 --lights 1 --size 64x36 --variants pixel --no-timing --quiet --ref-cache none --out $out/run" \
  2>&1 | grep -E "Time|Range"
rm -rf "$out"
for cache in fresh warm; do
  echo "ctest -j2, 3 runs, Mesa's shader cache $cache:"
  for i in 1 2 3; do
    rm -rf build/test-runs
    env=()
    [ "$cache" = fresh ] && env=(env "MESA_SHADER_CACHE_DIR=$(mktemp -d)")
    (cd build && "${env[@]}" /usr/bin/time -f "  %e s wall, %U s user, %S s system" ctest -j2 2>&1 >/dev/null | tail -1)
  done
done
