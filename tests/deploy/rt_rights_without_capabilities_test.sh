#!/bin/bash
# The hardened units give the agent no capability (empty CapabilityBoundingSet=,
# NoNewPrivileges=yes) and rely on the unit's limits for real time: run robot_agent as an
# unprivileged user exactly so (setpriv: no capabilities in any set, no_new_privs; prlimit:
# the unit's LimitRTPRIO=99, LimitMEMLOCK=infinity, LimitRTTIME=11s) and require that none of
# its real-time settings was refused (SCHED_FIFO of the loop and of the DDS threads, mlockall,
# RLIMIT_RTTIME), and that the loop thread really runs SCHED_FIFO.
#   rt_rights_without_capabilities_test.sh ROBOT_AGENT CONFIG WORK_DIR DOMAIN_ID
source "$(dirname "$0")/lib.sh"
agent="$1"; config="$2"; work="$3"; domain="$4"
command -v setpriv >/dev/null && command -v prlimit >/dev/null || { echo "SKIP: setpriv/prlimit missing"; exit 77; }
[ "$(id -u)" -eq 0 ] || { echo "SKIP: needs root to switch to an unprivileged user"; exit 77; }
# Setting the unit's limits needs what systemd has (CAP_SYS_RESOURCE: a hard RLIMIT_RTPRIO
# above the current one); a container without it cannot stand in for the unit.
if ! prlimit --rtprio=99 --memlock=unlimited --rttime=1000000 -- true 2>/dev/null; then
  echo "SKIP: cannot set the unit's RLIMIT_RTPRIO/MEMLOCK/RTTIME here (no CAP_SYS_RESOURCE; hard rtprio $(ulimit -Hr))"
  exit 77
fi
rm -rf "$work"; mkdir -p "$work"; chmod 0777 "$work"
set +e
prlimit --rtprio=99 --memlock=unlimited --rttime=1000000 -- \
  setpriv --reuid=nobody --regid=nogroup --clear-groups --no-new-privs --bounding-set=-all --inh-caps=-all \
  --ambient-caps=-all -- "$agent" -c "$config" --domain-id "$domain" --duration 4 -q --state-dir "$work" \
  --summary-file "$work/robot.yaml" >"$work/robot.out" 2>&1 &
pid=$!
sleep 2
loop_tid=$(grep -l '^satyrr.loop$' /proc/$pid/task/*/comm 2>/dev/null | head -1 | cut -d/ -f5)
policy=$(chrt -p "${loop_tid:-0}" 2>/dev/null | sed -n 's/.*scheduling policy: //p')
caps=$(grep '^CapEff' /proc/$pid/status 2>/dev/null | awk '{print $2}')
wait $pid
rc=$?
set -e
cat "$work/robot.out"
[ $rc -eq 0 ] || fail "robot_agent exited $rc without capabilities"
note "loop thread $loop_tid: $policy; CapEff $caps"
[ "$caps" = "0000000000000000" ] || fail "the agent had capabilities ($caps): the test did not drop them"
[ "$policy" = "SCHED_FIFO" ] || fail "the loop thread runs $policy, not SCHED_FIFO"
if grep -qi 'refused' "$work/robot.out"; then fail "a real-time setting was refused without capabilities"; fi
