#!/usr/bin/env bash
# A/B in one job: two builds' runs measured process by process in turn (A1 B1 A2 B2 A3 B3), so that
# both sides sample the same machine states, then `compare`d. Back-to-back runs on this machine ran in
# different speed states in about half the pairs (README, "How far to trust it here"); interleaved
# processes put each state's rounds on both sides.
# Usage: scripts/ab_compare.sh SHADEBENCH_A SHADEBENCH_B OUT_DIR [run options...]
#   run options default to --preset ci; ROUNDS (default 15) and PROCESSES (default 3) are passed as
#   --rounds and --processes (they override the options'). Writes OUT_DIR/base, OUT_DIR/new, OUT_DIR/compare.txt and .json; exits
#   with compare's status (0 nothing regressed, 1 a regression, 2 bad input).
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: scripts/ab_compare.sh SHADEBENCH_A SHADEBENCH_B OUT_DIR [run options...]" >&2; exit 2; }
sb_a=$1 sb_b=$2 out=$3
shift 3
for sb in "$sb_a" "$sb_b"; do [ -x "$sb" ] || { echo "ab_compare: '$sb' is not an executable" >&2; exit 2; }; done
opts=("$@")
[ ${#opts[@]} -gt 0 ] || opts=(--preset ci)
rounds=${ROUNDS:-15} processes=${PROCESSES:-3}
[ "$processes" -ge 1 ] && [ "$processes" -le "$rounds" ] || { echo "ab_compare: PROCESSES=$processes must lie in [1, ROUNDS=$rounds]" >&2; exit 2; }
[ ! -e "$out/base/results.csv" ] && [ ! -e "$out/new/results.csv" ] || { echo "ab_compare: '$out' already holds runs" >&2; exit 2; }
mkdir -p "$out"
new_failed=0
for k in $(seq 1 "$processes"); do
  last=$((k * rounds / processes))  # as run --processes splits them
  resume=()
  [ "$k" -gt 1 ] && resume=(--resume)
  order="base new"
  [ $((k % 2)) = 0 ] && order="new base"  # A B, B A, A B: neither side always runs second
  for side in $order; do
    sb=$sb_a
    [ "$side" = new ] && sb=$sb_b
    set +e
    "$sb" run "${opts[@]}" --rounds "$rounds" --processes "$processes" --stop-after-round "$last" \
      --out "$out/$side" ${resume[@]+"${resume[@]}"} --quiet >/dev/null
    rc=$?
    set -e
    [ "$rc" = 2 ] && { echo "ab_compare: the $side run failed (exit 2)" >&2; exit 2; }
    # A case of the new build that failed or rendered NaN/Inf is not compared (compare matches ok cases):
    # it fails the job here.
    [ "$side" = new ] && [ "$rc" = 1 ] && new_failed=1
  done
done
set +e
"$sb_b" compare "$out/base" "$out/new" --json "$out/compare.json" >"$out/compare.txt"
rc=$?
set -e
cat "$out/compare.txt"
if [ "$new_failed" = 1 ] && [ "$rc" = 0 ]; then
  echo "ab_compare: a case of the new build failed or rendered NaN/Inf pixels (see $out/new/results.csv)" >&2
  rc=1
fi
exit "$rc"
