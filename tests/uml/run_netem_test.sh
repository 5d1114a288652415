#!/bin/bash
# CTest wrapper for the fault suite's netem path (fault_netem_path_test). Where this kernel
# has sch_netem the test runs directly; otherwise inside the UML guest, whose kernel has it
# (and veth) as modules. Either way SATYRR_REQUIRE_NETEM=1 is set, so a missing netem fails
# instead of skipping.
#   run_netem_test.sh GUEST_DIR TIMEOUT_S -- command args...
set -u
export SATYRR_REQUIRE_NETEM=1
if [ -z "${SATYRR_FORCE_UML:-}" ] && [ "$(id -u)" -eq 0 ] &&
   unshare --net tc qdisc add dev lo root netem delay 1ms 2>/dev/null; then
  shift 3
  exec "$@"
fi
exec "$(dirname "$0")/uml_run.sh" "$@"
