#!/usr/bin/env bash
# The main job: set-up, build, the quick sweep (24 cases at 640x360, timed and scored), the stress suite
# (numerical stability, into RUN-stress), and the HTML report of both. Prints the run folder and the
# report's path. Extra arguments go to `shadebench run`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh >/dev/null
status=0
log=$(build/shadebench run --preset quick "$@") || status=$?
echo "$log"
run=$(printf '%s\n' "$log" | sed -n 's/^run folder: //p')
[ -n "$run" ] || exit "${status:-2}"
stress="${run%/}-stress"
stress_status=0
build/shadebench stress --out "$stress" | tail -5 || stress_status=$?
/usr/bin/python3 scripts/report.py "$run" --stress "$stress" | sed 's/^/report: /'
[ "$status" -ne 0 ] && exit "$status"
exit "$stress_status"
