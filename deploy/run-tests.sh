#!/bin/bash
# The whole test suite: installs what is missing, builds, runs every CTest label
# (unit, sim, loopback, socketcan, fault). Extra arguments go to ctest (e.g. -L unit).
# Both trees are built with warnings as errors (CI and development); the Release one catches
# what only -O3 warns.
set -euo pipefail
cd "$(dirname "$0")/.."
deploy/build.sh --release --werror   # build/ for the tests, build-release/ (Release, what ships) too
ctest --test-dir build --output-on-failure --timeout 900 -j"$(nproc)" "$@"
