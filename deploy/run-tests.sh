#!/bin/bash
# The whole test suite: installs what is missing, builds, runs every CTest label
# (unit, sim, loopback, socketcan, fault). Extra arguments go to ctest (e.g. -L unit).
set -euo pipefail
cd "$(dirname "$0")/.."
deploy/build.sh
ctest --test-dir build --output-on-failure --timeout 900 -j"$(nproc)" "$@"
