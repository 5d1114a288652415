#!/bin/bash
# Configures and builds the project (dependencies first):
#   deploy/build.sh             build/          RelWithDebInfo, everything (tests, benchmarks)
#   deploy/build.sh --release   also build-release/: Release (-O3), what the package ships
#                               (libraries, agents, tools; no tests): the package is made there
#   deploy/build.sh --werror    warnings as errors, for CI and development (deploy/run-tests.sh):
#                               build/ is refused when any of its objects compiled with a warning
#                               (the OBJECT.warnings files cmake/satyrr-warning-log keeps), so it
#                               is configured as without --werror and the demo's build is reused,
#                               never recompiled; build-release/ gets -Werror itself
#                               (SATYRR_WARNINGS_AS_ERRORS=ON). Without --werror warnings are only
#                               printed, so a newer compiler's warning never stops a user's build.
# Prints a progress line every 20 build steps (a first build of build/ takes ~10 min on 2
# cores, of build-release/ ~4 min); errors are shown in full.
set -euo pipefail
cd "$(dirname "$0")/.."
release=0
werror=()
for arg in "$@"; do
  case "$arg" in
    --release) release=1 ;;
    --werror) werror=(-DSATYRR_WARNINGS_AS_ERRORS=ON) ;;  # build-release/ only
    *) echo "usage: deploy/build.sh [--release] [--werror]" >&2; exit 2 ;;
  esac
done
deploy/install-deps.sh

build_tree() {  # build_tree DIR CMAKE_ARGS...
  local dir=$1; shift
  cmake -S . -B "$dir" -G Ninja "$@" >/dev/null
  echo "build: building into $dir/ ..."
  cmake --build "$dir" -j"$(nproc)" 2>&1 | awk -v dir="$dir" '
    /^\[[0-9]+\/[0-9]+\]/ { n++; if (n % 20 == 1) { print "build: " dir ": step " $1; fflush() } next }
    /^ninja: no work to do/ { next }
    { print; fflush() }'
}

# Warnings as errors on a tree that was built without -Werror: any object whose compile warned
# (its OBJECT.warnings file, kept until a clean compile of it) refuses the tree.
refuse_warnings() {  # refuse_warnings DIR
  local logs
  logs=$(find "$1" -name '*.warnings' -type f | sort)
  [ -z "$logs" ] && return 0
  echo "build: $1/ compiled with warnings (errors with --werror):" >&2
  while IFS= read -r log; do echo "--- ${log%.warnings}" >&2; cat "$log" >&2; done <<<"$logs"
  exit 1
}

build_tree build -DCMAKE_BUILD_TYPE=RelWithDebInfo
[ "${#werror[@]}" -gt 0 ] && refuse_warnings build
if [ "$release" -eq 1 ]; then
  build_tree build-release -DCMAKE_BUILD_TYPE=Release -DSATYRR_BUILD_TESTS=OFF "${werror[@]}"
  [ "${#werror[@]}" -gt 0 ] && refuse_warnings build-release
fi
echo "build: done"
