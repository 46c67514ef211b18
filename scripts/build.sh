#!/usr/bin/env bash
# Installs the Debian packages (scripts/setup.sh), then configures and builds shadebench in build/
# (Release). Idempotent: a second run only rebuilds what changed.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
