#!/usr/bin/env bash
# The main job: set-up, build, and the quick sweep (24 cases at 640x360), writing a run folder under
# results/ and saying where it is. Extra arguments go to `shadebench run`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh >/dev/null
build/shadebench run --preset quick "$@"
