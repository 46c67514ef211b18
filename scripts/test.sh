#!/usr/bin/env bash
# Set-up, build and every test: one CTest entry per test, on EGL/OSMesa (llvmpipe), the GLFW window
# tests under xvfb-run. Exit status 0 only when all pass.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
cd build
ctest -j"$(nproc)" --output-on-failure
