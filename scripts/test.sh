#!/usr/bin/env bash
# Set-up, build and every test: the headless suite on EGL/OSMesa (llvmpipe) and the GLFW window path
# under xvfb-run. Exit status 0 only when all pass.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
cd build
ctest --output-on-failure
