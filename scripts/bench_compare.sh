#!/usr/bin/env bash
# How trustworthy is `compare` as a CI gate on this (noisy) machine?
#  1. Ten A/A pairs: the same build, `--preset ci`, back to back; counts the pairs compare flags
#     (target: none of ten).
#  2. Sensitivity: the second run of the first pairs with every case's frame times but the
#     calibration's scaled by 1 + s; reports the smallest s that compare flags (target: at most the
#     threshold plus 3 points, 8% at the default 5%).
# Usage: scripts/bench_compare.sh [PAIRS] [BUILD_DIR]
set -euo pipefail
pairs=${1:-10}
build=${2:-build}
sb="$build/shadebench"
[ -x "$sb" ] || { echo "bench_compare: $sb not built (run the README's test command first)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
false_alarms=0
for i in $(seq 1 "$pairs"); do
  "$sb" run --preset ci --quiet --out "$tmp/a$i" >/dev/null
  "$sb" run --preset ci --quiet --out "$tmp/b$i" >/dev/null
  set +e
  "$sb" compare "$tmp/a$i" "$tmp/b$i" >"$tmp/cmp$i.txt"
  rc=$?
  set -e
  summary=$(grep 'matched cases' "$tmp/cmp$i.txt")
  echo "A/A pair $i: exit $rc; $summary"
  [ "$rc" = 1 ] && false_alarms=$((false_alarms + 1)) && grep -E 'REGRESSION|QUALITY' "$tmp/cmp$i.txt" || true
done
echo "A/A: compare flagged $false_alarms of $pairs pairs (target 0)"

scale() {  # scale SRC DST FACTOR: every case's frame times but the calibration's times FACTOR
  rm -rf "$2"
  cp -r "$1" "$2"
  /usr/bin/python3 - "$1/frames.csv" "$2/frames.csv" "$3" <<'PY'
import csv, sys
src, dst, f = sys.argv[1], sys.argv[2], float(sys.argv[3])
rows = list(csv.reader(open(src)))
with open(dst, "w", newline="") as out:
    w = csv.writer(out)
    w.writerow(rows[0])
    for r in rows[1:]:
        if r[0] != "calibration":
            r[3] = repr(float(r[3]) * f)
        w.writerow(r)
PY
}
for i in 1 2 3; do
  [ "$i" -le "$pairs" ] || break
  found=""
  for s in 0.01 0.02 0.03 0.04 0.05 0.06 0.07 0.08 0.09 0.10 0.12 0.15 0.20; do
    scale "$tmp/b$i" "$tmp/s" "$(awk -v s="$s" 'BEGIN{print 1+s}')"
    set +e
    "$sb" compare "$tmp/a$i" "$tmp/s" >"$tmp/scmp.txt"
    rc=$?
    set -e
    flagged=$(grep -c 'REGRESSION' "$tmp/scmp.txt" || true)
    if [ "$rc" = 1 ] && [ -z "$found" ]; then found="$s ($flagged of 24 cases flagged)"; fi
  done
  echo "sensitivity, pair $i: smallest slowdown flagged: ${found:-none up to 20%}"
done
