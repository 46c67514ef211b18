#!/usr/bin/env bash
# Renders a run folder's report.html in headless Chromium (Debian `chromium`, installed here if
# missing), fails on any console error, and writes a full-page screenshot beside the report.
# Usage: scripts/check_report.sh RUN_DIR
set -euo pipefail
run=$(cd "${1:?usage: check_report.sh RUN_DIR}" && pwd)
[ -f "$run/report.html" ] || { echo "check_report: $run/report.html missing (run scripts/report.py first)" >&2; exit 2; }
if ! command -v chromium >/dev/null; then
  echo "check_report: installing chromium"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends chromium >/dev/null
fi
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
# Flags from docs/machine.md: without the background-networking ones Chromium floods the closed network.
flags=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking
       --disable-component-update --disable-sync --user-data-dir="$profile" --enable-logging=stderr --v=0)
chromium "${flags[@]}" --window-size=1400,9000 --screenshot="$run/report-screenshot.png" "file://$run/report.html" \
  >"$profile/log.txt" 2>&1 || true
# Console messages of the page are logged as ":CONSOLE:" lines (console.error, uncaught exceptions).
errors=$(grep -E ':CONSOLE|Uncaught' "$profile/log.txt" || true)
# Chromium does not log a missing local image at this verbosity: check every src and href on disk.
missing=$(grep -oE '(src|href)="[^"#]+"' "$run/report.html" | sed -E 's/^(src|href)="//; s/"$//' | sort -u |
  while IFS= read -r f; do [ -e "$run/$f" ] || echo "missing file: $f"; done)
errors=$(printf '%s\n%s' "$errors" "$missing" | sed '/^$/d')
echo "screenshot: $run/report-screenshot.png"
if [ -n "$errors" ]; then
  echo "check_report: the page logged errors:" >&2
  echo "$errors" >&2
  exit 1
fi
echo "check_report: no console errors"
