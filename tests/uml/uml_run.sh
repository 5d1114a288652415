#!/bin/bash
# Runs one command inside the UML guest prepared by prepare_guest.sh, with vcan0 up, in
# the current directory and with the current environment (plus SATYRR_IN_UML_GUEST=1 and
# SATYRR_REQUIRE_SOCKETCAN=1, which turn a missing CAN stack from a skip into a failure).
#   uml_run.sh GUEST_DIR TIMEOUT_S -- command args...
# Exit status: the command's, carried back in a file (UML itself always exits 0); 124 on
# timeout; 125 when the guest never reported.
set -u
GUEST=$(realpath "$1"); TIMEOUT=$2; shift 3
[ -f "$GUEST/.ready" ] || { echo "uml_run: guest not prepared in $GUEST" >&2; exit 125; }
JOB=$(mktemp -d "${TMPDIR:-/tmp}/satyrr-uml.XXXXXX")
trap 'rm -rf "$JOB"' EXIT
realpath "$GUEST/ip" >"$JOB/ip_path"
{
  export -p
  echo "export SATYRR_IN_UML_GUEST=1 SATYRR_REQUIRE_SOCKETCAN=1"
  printf 'cd %q || exit 96\n' "$PWD"
  printf 'exec'; printf ' %q' "$@"; printf '\n'
} >"$JOB/cmd.sh"
mkdir -p "$JOB/uml"
# UML opens ./root_fs and writes ~/.uml: start it from the scratch dir with uml_dir=.
# It calls setsid() itself, so start it as its own group leader and kill the group.
(cd "$JOB" && exec setsid "$GUEST/linux" mem=384M "initrd=$GUEST/initramfs.cpio" "uml_dir=$JOB/uml" \
   con=null ssl=null "con0=null,fd:3" stderr=0 quiet "satyrr_job=$JOB" 3>"$JOB/console.log" \
   </dev/null >/dev/null 2>&1) &
PID=$!
deadline=$((SECONDS + TIMEOUT))
while kill -0 "$PID" 2>/dev/null; do
  if [ "$SECONDS" -ge "$deadline" ]; then
    kill -KILL -- "-$PID" 2>/dev/null
    wait "$PID" 2>/dev/null
    [ -f "$JOB/out.log" ] && cat "$JOB/out.log"
    echo "uml_run: guest timed out after ${TIMEOUT}s; console:" >&2
    tail -20 "$JOB/console.log" >&2
    exit 124
  fi
  sleep 0.1
done
wait "$PID" 2>/dev/null
kill -KILL -- "-$PID" 2>/dev/null  # stray helpers
[ -f "$JOB/out.log" ] && cat "$JOB/out.log"
if [ ! -f "$JOB/rc" ]; then
  echo "uml_run: guest did not report an exit status; console:" >&2
  tail -30 "$JOB/console.log" >&2
  exit 125
fi
exit "$(cat "$JOB/rc")"
