#!/bin/bash
# cmake/satyrr-warning-log: a compile that warns leaves OBJECT.warnings (and its output still
# reaches the terminal), a clean compile of the same object removes it, a failing compile
# keeps its exit status; deploy/build.sh --werror refuses a tree by those files.
#   warning_log_test.sh LAUNCHER CXX WORK_DIR
set -euo pipefail
launcher=$1 cxx=$2 dir=$3
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir"
printf 'int f() { int unused = 1; return 0; }\n' >warns.cpp
printf 'int f() { return 0; }\n' >clean.cpp
printf 'int f() { return }\n' >broken.cpp
fail() { echo "FAIL: $*" >&2; exit 1; }

"$launcher" "$cxx" -Wall -c warns.cpp -o f.o 2>out.txt || fail "a compile that only warns must succeed"
grep -q "warning:" out.txt || fail "the warning must still be printed"
[ -s f.o.warnings ] || fail "a compile that warned must leave f.o.warnings"
grep -q "unused" f.o.warnings || fail "f.o.warnings must hold the compiler's warning"
echo "ok: warned compile kept f.o.warnings"

"$launcher" "$cxx" -Wall -c clean.cpp -o f.o 2>out.txt || fail "a clean compile must succeed"
[ ! -e f.o.warnings ] || fail "a clean compile of the object must remove f.o.warnings"
echo "ok: clean compile removed f.o.warnings"

set +e
"$launcher" "$cxx" -Wall -c broken.cpp -o g.o 2>out.txt
rc=$?
set -e
[ "$rc" -ne 0 ] || fail "a failing compile must keep its non-zero exit status"
grep -q "error:" out.txt || fail "the error must still be printed"
echo "ok: failing compile exit status $rc kept"
ls ./*.[0-9]* 2>/dev/null && fail "no temporary output may be left behind"
echo "ok: no temporary files left"
