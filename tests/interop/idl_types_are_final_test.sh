#!/bin/bash
# Every struct and enum in idl/ says @final on the line before it (idl/README.md: why), and
# CycloneDDS's idlc compiles every file without a warning (it warns about an implicit
# extensibility).
#   idl_types_are_final_test.sh IDLC IDL_DIR SCRATCH_DIR
set -euo pipefail
fail() { echo "FAIL: $*" >&2; exit 1; }
idlc="$1"; idl_dir="$2"; scratch="$3"
rm -rf "$scratch"; mkdir -p "$scratch"
shopt -s nullglob
files=("$idl_dir"/*.idl)
[ ${#files[@]} -gt 0 ] || fail "no .idl files in $idl_dir"
types=0
for f in "${files[@]}"; do
  # A declaration is a line that starts with `struct NAME` or `enum NAME`.
  missing=$(awk '/^[ \t]*(struct|enum)[ \t]+[A-Za-z_]/ { if (prev !~ /^[ \t]*@final[ \t]*$/) print FILENAME ":" FNR ": " $0 }
                 NF { prev = $0 }' "$f")
  [ -z "$missing" ] || fail "type without @final on the line before it:
$missing"
  types=$((types + $(grep -cE '^[[:space:]]*(struct|enum)[[:space:]]+[A-Za-z_]' "$f" || true)))
  out=$("$idlc" -I "$idl_dir" -o "$scratch" "$f" 2>&1) || fail "idlc failed on $f: $out"
  [ -z "$out" ] || fail "idlc warns on $f: $out"
done
echo "-- ${#files[@]} IDL files, $types types, all @final; idlc silent"
