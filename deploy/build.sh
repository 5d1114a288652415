#!/bin/bash
# Configures and builds the project (dependencies first):
#   deploy/build.sh             build/          RelWithDebInfo, everything (tests, benchmarks)
#   deploy/build.sh --release   also build-release/: Release (-O3), what the package ships
#                               (libraries, agents, tools; no tests): the package is made there
#   deploy/build.sh --werror    warnings as errors (SATYRR_WARNINGS_AS_ERRORS=ON): for CI and
#                               development (deploy/run-tests.sh). Without it a tree keeps what
#                               it was configured with (a new tree: warnings printed only), so a
#                               newer compiler's warning never stops a user's build.
# Prints a progress line every 20 build steps (a first build of build/ takes ~10 min on 2
# cores, of build-release/ ~4 min); errors are shown in full.
set -euo pipefail
cd "$(dirname "$0")/.."
release=0
werror=()
for arg in "$@"; do
  case "$arg" in
    --release) release=1 ;;
    --werror) werror=(-DSATYRR_WARNINGS_AS_ERRORS=ON) ;;
    *) echo "usage: deploy/build.sh [--release] [--werror]" >&2; exit 2 ;;
  esac
done
deploy/install-deps.sh

build_tree() {  # build_tree DIR CMAKE_ARGS...
  local dir=$1; shift
  cmake -S . -B "$dir" -G Ninja "${werror[@]}" "$@" >/dev/null
  echo "build: building into $dir/ ..."
  cmake --build "$dir" -j"$(nproc)" 2>&1 | awk -v dir="$dir" '
    /^\[[0-9]+\/[0-9]+\]/ { n++; if (n % 20 == 1) { print "build: " dir ": step " $1; fflush() } next }
    /^ninja: no work to do/ { next }
    { print; fflush() }'
}

build_tree build -DCMAKE_BUILD_TYPE=RelWithDebInfo
if [ "$release" -eq 1 ]; then
  build_tree build-release -DCMAKE_BUILD_TYPE=Release -DSATYRR_BUILD_TESTS=OFF
fi
echo "build: done"
