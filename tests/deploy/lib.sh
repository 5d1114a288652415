# Shared by the deployment test scripts: strict mode, failure with a message, checks.
set -euo pipefail
fail() { echo "FAIL: $*" >&2; exit 1; }
note() { echo "-- $*"; }
expect_file() { [ -f "$1" ] || fail "missing file $1"; }
