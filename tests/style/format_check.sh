#!/bin/bash
# The formatter, enforced: every tracked C/C++ file of the tree is as clang-format (the
# repository's .clang-format) writes it. A file that is not: its name and clang-format's
# first complaints, and the fix (`deploy/format.sh`).
#   format_check.sh SOURCE_DIR [CLANG_FORMAT]
set -euo pipefail
src=$1
fmt=${2:-clang-format}
cd "$src"
command -v "$fmt" >/dev/null || { echo "format_check: $fmt not found (Debian package clang-format)" >&2; exit 1; }
mapfile -t files < <(deploy/format.sh --list)
[ "${#files[@]}" -gt 100 ] || { echo "format_check: only ${#files[@]} files found: is $src the tree?" >&2; exit 1; }
bad=()
for f in "${files[@]}"; do
  if ! "$fmt" --dry-run -Werror "$f" >/dev/null 2>&1; then bad+=("$f"); fi
done
echo "format_check: ${#files[@]} files, ${#bad[@]} not formatted"
if [ "${#bad[@]}" -gt 0 ]; then
  for f in "${bad[@]:0:20}"; do
    echo "--- $f"
    "$fmt" --dry-run "$f" 2>&1 | head -n 6
  done
  echo "format_check: run deploy/format.sh to format them" >&2
  exit 1
fi
