#!/bin/bash
# The linter, enforced on the pure cores: clang-tidy (the repository's .clang-tidy, a curated
# set of checks) over every source file of the cores that tests/architecture checks, with the
# build's compile_commands.json. Any diagnostic fails the test, with the file, line and check.
#   tidy_check.sh BUILD_DIR SOURCE_LIST_FILE [CLANG_TIDY]
# (The other libraries include Fast DDS, whose headers make clang-tidy 20-30 s per file on
# this 2-core machine: the cores' ~100 files fit the test command's time, the whole tree does
# not; deploy/tidy.sh runs it on any files by hand.)
set -euo pipefail
build=$1
list=$2
tidy=${3:-clang-tidy}
command -v "$tidy" >/dev/null || { echo "tidy_check: $tidy not found (Debian package clang-tidy)" >&2; exit 1; }
[ -f "$build/compile_commands.json" ] || { echo "tidy_check: no $build/compile_commands.json" >&2; exit 1; }
mapfile -t files < <(tr ';' '\n' <"$list" | grep -E '\.(cpp|c)$' | sort -u)
[ "${#files[@]}" -gt 20 ] || { echo "tidy_check: only ${#files[@]} core sources listed in $list" >&2; exit 1; }
jobs=$(nproc)
out=$(mktemp)
trap 'rm -f "$out"' EXIT
start=$(date +%s)
printf '%s\n' "${files[@]}" | xargs -P "$jobs" -n 4 "$tidy" -p "$build" --quiet 2>/dev/null >"$out" || true
n=$(grep -c 'warning:\|error:' "$out" || true)
echo "tidy_check: ${#files[@]} core sources, $n diagnostics, $(( $(date +%s) - start )) s on $jobs cores"
if [ "$n" -gt 0 ]; then
  grep -A3 'warning:\|error:' "$out" | head -n 120
  exit 1
fi
