#!/usr/bin/env bash
# The code's own rules, checked by CI (.ci/run) on a configured build/ (compile_commands.json):
#   formatting  every tracked C++ file as clang-format (.clang-format) writes it
#   size        no function in harness/, scenes/ or variants/ longer than 80 lines (clang-tidy's
#               readability-function-size; a data table says NOLINT(readability-function-size))
# Exit status 0 only when both hold; each offender is named.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -f build/compile_commands.json ] || { echo "check_code: build/compile_commands.json is missing (scripts/build.sh first)" >&2; exit 2; }
status=0
mapfile -t cxx < <(git ls-files '*.cpp' '*.h')
if ! clang-format --dry-run --Werror "${cxx[@]}" 2>/tmp/check_code_format.$$; then
  grep -o '^[^:]*:[0-9]*' /tmp/check_code_format.$$ | sort -u | head -40 >&2
  echo "check_code: formatting differs from .clang-format in the files above (clang-format -i FILE)" >&2
  status=1
fi
rm -f /tmp/check_code_format.$$
echo "check_code: formatting checked, ${#cxx[@]} files"
mapfile -t sources < <(git ls-files 'harness/*.cpp' 'scenes/*.cpp' 'variants/*.cpp' | grep -v image_io_oiio.cpp)
config='{Checks: "-*,readability-function-size", WarningsAsErrors: "readability-function-size",
         CheckOptions: [{key: readability-function-size.LineThreshold, value: 80}]}'
# The build's own warnings are gcc's business (-Werror in the ci preset): clang-tidy judges sizes alone.
if ! printf '%s\n' "${sources[@]}" | xargs -P"$(nproc)" -n4 clang-tidy -p build --quiet --config="$config" \
       --extra-arg=-Wno-everything >/tmp/check_code_tidy.$$ 2>&1; then
  grep -E 'error:|note: [0-9]+ lines' /tmp/check_code_tidy.$$ | head -40 >&2 || true
  echo "check_code: functions longer than 80 lines (split them into named phases)" >&2
  status=1
fi
rm -f /tmp/check_code_tidy.$$
echo "check_code: function sizes checked, ${#sources[@]} files"
exit $status
