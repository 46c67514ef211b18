#!/usr/bin/env bash
# Installs the Debian packages (scripts/setup.sh), then configures and builds shadebench in build/ with
# the CMake preset SHADEBENCH_PRESET (default release; CI: ci, warnings as errors; CMakePresets.json).
# Idempotent: a second run only rebuilds what changed.
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${SHADEBENCH_PRESET:-release}
scripts/setup.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j"$(nproc)"
