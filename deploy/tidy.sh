#!/bin/bash
# The linter by hand: clang-tidy (the repository's curated .clang-tidy) over C/C++ sources with
# build/'s compile_commands.json; prints every diagnostic, exits 1 when there is one.
#   deploy/tidy.sh                 the .cpp/.c files changed since the last commit on main's
#                                  first parent (git diff HEAD~1), i.e. what a change touches
#   deploy/tidy.sh --since REV     the files changed since REV
#   deploy/tidy.sh FILE...         these files
# Not part of the test command: on this 2-core machine clang-tidy takes 5-35 s per file (Eigen
# and Fast DDS headers), about 30 min for the 70 sources of the pure cores alone.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-tidy >/dev/null || { echo "tidy: clang-tidy not found (Debian package clang-tidy)" >&2; exit 1; }
[ -f build/compile_commands.json ] || { echo "tidy: build/compile_commands.json missing (deploy/build.sh first)" >&2; exit 1; }
since=HEAD~1
files=()
case "${1:-}" in
  --since) since=$2; shift 2 ;;
esac
if [ $# -gt 0 ]; then files=("$@"); else
  mapfile -t files < <(git diff --name-only --diff-filter=AM "$since" -- '*.cpp' '*.c')
fi
[ "${#files[@]}" -gt 0 ] || { echo "tidy: no source files to check"; exit 0; }
out=$(mktemp)
trap 'rm -f "$out"' EXIT
start=$(date +%s)
printf '%s\n' "${files[@]}" | xargs -P "$(nproc)" -n 2 clang-tidy -p build --quiet 2>/dev/null >"$out" || true
n=$(grep -c 'warning:\|error:' "$out" || true)
echo "tidy: ${#files[@]} files, $n diagnostics, $(( $(date +%s) - start )) s"
[ "$n" -eq 0 ] || { cat "$out"; exit 1; }
