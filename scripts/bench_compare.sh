#!/usr/bin/env bash
# How trustworthy is `compare` as a CI gate on this (noisy) machine?
#  1. Ten A/A pairs: the same build, `--preset ci`, back to back; counts the pairs compare flags
#     (target: none of ten).
#  2. Sensitivity: the second run of each pair with every case's frame times (ms and cpu_ms) but the
#     calibration's scaled by 1 + s; reports the smallest s that compare flags (target: at most the
#     threshold plus 3 points, 8% at the default 5%).
#  3. Sensitivity to a slowdown of one case alone (ONE, default the 1e4-triangle 8-light pixel case).
#  4. The protocol of a CI job that keeps its last runs: the two runs of pair i-1 pooled as the
#     baseline of run a_i; counts false alarms and runs with unreliable cases.
#  5. With INTERLEAVED=N: N more A/A pairs whose processes alternate (scripts/ab_compare.sh with this
#     build on both sides, the protocol of an A/B job), with the same counts and sensitivities.
# Pairs whose runs shared no machine state for 9 rounds are judged across states (a change must pass a
# wider margin, `compare --help`), so the scan of s goes on to 100%. "flagged" is compare's exit 1: a
# case's regression or the suite's (the geometric mean over the cases); the note says which.
# Usage: scripts/bench_compare.sh [PAIRS] [BUILD_DIR]
#   KEEP=DIR   keep the run folders in DIR (a1, b1, a2, ...) instead of a temporary folder
#   REUSE=DIR  judge the run folders already in DIR instead of running new ones
#   ONE=CASE   the case slowed alone in step 3
#   COMPARE_ARGS="..."  more options for every compare call, e.g. "--response FILE" (shadebench fit-response)
#   FIT=N      first run N more pairs into DIR/fit (or reuse them with REUSE) and fit each case's response
#              to the dense calibration from those 2N runs (shadebench fit-response); every compare then
#              uses it (--response), so the A/A pairs are judged by a response fitted on other runs
set -euo pipefail
pairs=${1:-10}
build=${2:-build}
sb="$build/shadebench"
read -r -a compare_args <<< "${COMPARE_ARGS:-}"
[ -x "$sb" ] || { echo "bench_compare: $sb not built (run the README's test command first)" >&2; exit 2; }
if [ -n "${REUSE:-}" ]; then
  runs=$REUSE
elif [ -n "${KEEP:-}" ]; then
  runs=$KEEP
  mkdir -p "$runs"
else
  runs=$(mktemp -d)
  trap 'rm -rf "$runs"' EXIT
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"; [ -n "${REUSE:-}${KEEP:-}" ] || rm -rf "$runs"' EXIT
fit=${FIT:-0}
if [ "$fit" -gt 0 ]; then
  for i in $(seq 1 "$fit"); do
    for side in a b; do
      if [ -z "${REUSE:-}" ]; then
        rm -rf "$runs/fit/$side$i"
        "$sb" run --preset ci --quiet --out "$runs/fit/$side$i" >/dev/null
      fi
    done
  done
  fit_runs=()
  for i in $(seq 1 "$fit"); do fit_runs+=("$runs/fit/a$i" "$runs/fit/b$i"); done
  "$sb" fit-response "$runs/response.json" "${fit_runs[@]}" >"$tmp/fit.txt"
  echo "fitted the response on $((2 * fit)) runs: $runs/response.json ($(grep -c lightmap "$tmp/fit.txt") lightmapped cases:$(grep lightmap "$tmp/fit.txt" | awk '{printf " %s", $2}'))"
  compare_args+=(--response "$runs/response.json")
fi
# judge LABEL DIR... : compare the run folders (baselines..., new), print the summary (and what
# regressed); counts into alarms, improved and unjudged.
alarms=0 improved=0 unjudged=0
judge() {
  local label=$1 rc summary
  shift
  set +e
  "$sb" compare "$@" "${compare_args[@]}" >"$tmp/cmp.txt"
  rc=$?
  set -e
  summary=$(grep 'matched cases' "$tmp/cmp.txt" || echo "compare gave no summary (exit $rc)")
  echo "$label: exit $rc; $summary"
  [ "$rc" = 1 ] && alarms=$((alarms + 1)) && grep -E 'REGRESSION|QUALITY' "$tmp/cmp.txt" || true
  grep -q ' 0 improvement(s).*suite [a-zA-Z]*$' <<<"$summary" && ! grep -q 'suite improvement' <<<"$summary" || improved=$((improved + 1))
  grep -q ' [1-9][0-9]* unreliable' <<<"$summary" && unjudged=$((unjudged + 1)) || true
}
for i in $(seq 1 "$pairs"); do
  if [ -z "${REUSE:-}" ]; then
    rm -rf "$runs/a$i" "$runs/b$i"
    "$sb" run --preset ci --quiet --out "$runs/a$i" >/dev/null
    "$sb" run --preset ci --quiet --out "$runs/b$i" >/dev/null
  fi
  judge "A/A pair $i" "$runs/a$i" "$runs/b$i"
done
echo "A/A: compare flagged $alarms of $pairs pairs (target 0)"
echo "A/A: $improved of $pairs pairs had a false improvement; $unjudged had unreliable cases (no common machine state)"

scale() {  # scale SRC DST FACTOR [CASE]: the frame times (ms and cpu_ms) of every case but the
           # calibrations (calibration, calibration-dense, calibration-texture), or of CASE alone, times FACTOR
  rm -rf "$2"
  mkdir -p "$2"
  cp "$1/meta.json" "$1/results.csv" "$2/"  # all compare reads, besides frames.csv
  /usr/bin/python3 - "$1/frames.csv" "$2/frames.csv" "$3" "${4:-}" <<'PY'
import csv, sys
src, dst, f, only = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4]
rows = list(csv.reader(open(src)))
cols = [rows[0].index(c) for c in ("ms", "cpu_ms") if c in rows[0]]
with open(dst, "w", newline="") as out:
    w = csv.writer(out)
    w.writerow(rows[0])
    for r in rows[1:]:
        if not r[0].startswith("calibration") and (not only or r[0] == only):
            for c in cols:
                if r[c]:
                    r[c] = repr(float(r[c]) * f)
        w.writerow(r)
PY
}
smallest_flagged() {  # smallest_flagged BASE_DIR NEW_DIR [CASE]
  local found="" s
  for s in 0.01 0.02 0.03 0.04 0.05 0.06 0.07 0.08 0.09 0.10 0.12 0.15 0.20 0.25 0.30 0.40 0.50 0.70 1.00; do
    scale "$2" "$tmp/s" "$(awk -v s="$s" 'BEGIN{print 1+s}')" "${3:-}"
    set +e
    "$sb" compare "$1" "$tmp/s" "${compare_args[@]}" >"$tmp/scmp.txt"
    rc=$?
    set -e
    if [ "$rc" = 1 ]; then
      found="$s ($(grep 'matched cases' "$tmp/scmp.txt" | grep -o '[0-9]* regression(s)' | head -1) of $(grep -o '^[0-9]* matched cases' "$tmp/scmp.txt"))"
      if grep -q 'suite REGRESSION' "$tmp/scmp.txt"; then found="$found and the suite"; fi
      break
    fi
  done
  unreliable=$(grep 'matched cases' "$tmp/scmp.txt" | grep -o '[0-9]* unreliable' || echo "no summary:")
  echo "${found:-none up to 100%} [$unreliable at the last step]"
}
for i in $(seq 1 "$pairs"); do
  echo "sensitivity, pair $i: every case slower: smallest slowdown flagged: $(smallest_flagged "$runs/a$i" "$runs/b$i")"
done
one=${ONE:-spheres-t10000-l8-pixel-640x360}  # the lecture's per-pixel shading, mid-size
for i in $(seq 1 "$pairs"); do
  echo "sensitivity, pair $i: $one alone slower: smallest slowdown flagged: $(smallest_flagged "$runs/a$i" "$runs/b$i" "$one")"
done
alarms=0 improved=0 unjudged=0
for i in $(seq 2 "$pairs"); do
  p=$((i - 1))
  judge "pooled baselines a$p b$p -> a$i" "$runs/a$p" "$runs/b$p" "$runs/a$i"
done
echo "pooled: compare flagged $alarms of $((pairs > 0 ? pairs - 1 : 0)) runs against the previous pair's two runs; $improved had false improvements, $unjudged unreliable cases"
interleaved=${INTERLEAVED:-0}
[ "$interleaved" -gt 0 ] || exit 0
alarms=0 improved=0 unjudged=0
for i in $(seq 1 "$interleaved"); do
  if [ -z "${REUSE:-}" ]; then
    rm -rf "$runs/ab$i"
    set +e
    "$(dirname "$0")/ab_compare.sh" "$sb" "$sb" "$runs/ab$i" >/dev/null
    [ $? = 2 ] && echo "interleaved pair $i: ab_compare.sh failed (exit 2)"
    set -e
  fi
  judge "interleaved A/A pair $i" "$runs/ab$i/base" "$runs/ab$i/new"
done
echo "interleaved A/A: compare flagged $alarms of $interleaved pairs; $improved had a false improvement, $unjudged unreliable cases"
for i in $(seq 1 "$interleaved"); do
  echo "interleaved sensitivity, pair $i: every case slower: smallest slowdown flagged: $(smallest_flagged "$runs/ab$i/base" "$runs/ab$i/new")"
done
for i in $(seq 1 "$interleaved"); do
  echo "interleaved sensitivity, pair $i: $one alone slower: smallest slowdown flagged: $(smallest_flagged "$runs/ab$i/base" "$runs/ab$i/new" "$one")"
done
