#!/bin/bash
# Configures and builds the project into build/ (dependencies first). Prints a progress line
# every 20 build steps (a first build takes ~10 min on 2 cores); errors are shown in full.
set -euo pipefail
cd "$(dirname "$0")/.."
deploy/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
echo "build: building into build/ ..."
cmake --build build -j"$(nproc)" 2>&1 | awk '
  /^\[[0-9]+\/[0-9]+\]/ { n++; if (n % 20 == 1) { print "build: step " $1; fflush() } next }
  /^ninja: no work to do/ { next }
  { print; fflush() }'
echo "build: done"
