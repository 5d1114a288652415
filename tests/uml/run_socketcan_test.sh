#!/bin/bash
# CTest wrapper for tests labelled socketcan. On a host that has vcan0 the test runs
# directly (with SATYRR_REQUIRE_SOCKETCAN=1, so it cannot pass as skipped); otherwise it
# runs inside the UML guest.
#   run_socketcan_test.sh GUEST_DIR TIMEOUT_S -- command args...
set -u
if [ -d /sys/class/net/vcan0 ] && [ -z "${SATYRR_FORCE_UML:-}" ]; then
  shift 3
  SATYRR_REQUIRE_SOCKETCAN=1 exec "$@"
fi
exec "$(dirname "$0")/uml_run.sh" "$@"
