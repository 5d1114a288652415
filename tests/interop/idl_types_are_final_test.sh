#!/bin/bash
# Every struct and enum in idl/ says @final on the line before it (idl/README.md: why), and
# CycloneDDS's idlc compiles every file without a warning (it warns about an implicit
# extensibility).
#   idl_types_are_final_test.sh IDLC SCRATCH_DIR IDL_DIR...
# (the wire's IDL generated from the ROS 2 package's .msg files, and idl/ with the hello).
set -euo pipefail
fail() { echo "FAIL: $*" >&2; exit 1; }
idlc="$1"; scratch="$2"; shift 2
rm -rf "$scratch"; mkdir -p "$scratch"
shopt -s nullglob
types=0
nfiles=0
for idl_dir in "$@"; do
files=("$idl_dir"/*.idl)
[ ${#files[@]} -gt 0 ] || fail "no .idl files in $idl_dir"
nfiles=$((nfiles + ${#files[@]}))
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
done
echo "-- $nfiles IDL files, $types types, all @final; idlc silent"
