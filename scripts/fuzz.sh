#!/usr/bin/env bash
# Fuzzes the readers of untrusted files (scene files, OBJ meshes, run folders) with libFuzzer under
# AddressSanitizer and UBSan, each for FUZZ_SECONDS (default 60) from the committed seed corpus in
# tests/fuzz/corpus. Exit status 0 only when no target crashed, hung or leaked; a crashing input is
# kept in build-fuzz/artifacts/ (turn it into a regression test in tests/app/hostile_input_test.cpp).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${FUZZ_SECONDS:-60}
scripts/setup.sh
cmake -S tests/fuzz -B build-fuzz -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build-fuzz -j"$(nproc)" >/dev/null
mkdir -p build-fuzz/artifacts
status=0
for target in scene_file obj run_folder arguments; do
  work=build-fuzz/corpus/$target
  mkdir -p "$work"
  cp -n tests/fuzz/corpus/$target/* "$work/" 2>/dev/null || true
  log=build-fuzz/$target.log
  # -seed fixes the mutation sequence; -timeout makes an input slower than 10 s a hang; -rss_limit_mb a blow-up.
  if build-fuzz/fuzz_$target -seed=1 -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix=build-fuzz/artifacts/$target- "$work" >"$log" 2>&1; then
    result=ok
  else
    result=FAILED
    status=1
    tail -40 "$log" >&2
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  echo "fuzz: $target: $result, $runs inputs in ${seconds} s, corpus $(ls "$work" | wc -l) files"
done
exit $status
