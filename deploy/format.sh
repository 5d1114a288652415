#!/bin/bash
# Formats every C/C++ file of the tree with clang-format (the repository's .clang-format);
# tests/style's format_check (label unit, so the README's test command and CI) fails on a file
# that is not formatted.
#   deploy/format.sh           format in place
#   deploy/format.sh --list    print the files it formats (tracked by git, or found when the
#                              tree is not a git checkout), generated and build trees excluded
set -euo pipefail
cd "$(dirname "$0")/.."
list() {
  if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    git ls-files -- '*.cpp' '*.hpp' '*.c' '*.h'
  else
    find . -path ./build -prune -o -path './build-*' -prune -o -path ./.git -prune -o \
      \( -name '*.cpp' -o -name '*.hpp' -o -name '*.c' -o -name '*.h' \) -type f -print | sed 's|^\./||' | sort
  fi
}
if [ "${1:-}" = "--list" ]; then list; exit 0; fi
[ $# -eq 0 ] || { echo "usage: deploy/format.sh [--list]" >&2; exit 2; }
list | xargs -r clang-format -i
echo "format: $(list | wc -l) files formatted"
