#!/bin/bash
# Both agents as installed by the package (its /usr/bin binaries, its /etc/satyrr/sim
# profile and /etc/satyrr/dds profiles) run a few seconds over DDS loopback: the HMI's
# commands reach the robot and the robot's states come back.
#   installed_agents_loopback_test.sh PKG_DIR DOMAIN_ID
source "$(dirname "$0")/lib.sh"
root="$1/root"; domain="$2"
work="$1/agents-loopback"; rm -rf "$work"; mkdir -p "$work"
for f in usr/bin/robot_agent usr/bin/hmi_agent etc/satyrr/sim/robot.yaml etc/satyrr/sim/hmi.yaml; do
  expect_file "$root/$f"
done
"$root/usr/bin/robot_agent" -c "$root/etc/satyrr/sim/robot.yaml" --domain-id "$domain" --duration 7 -q \
  --summary-file "$work/robot.yaml" >"$work/robot.out" 2>&1 &
robot_pid=$!
trap 'kill $robot_pid 2>/dev/null || true' EXIT
set +e
"$root/usr/bin/hmi_agent" -c "$root/etc/satyrr/sim/hmi.yaml" --domain-id "$domain" --duration 5 -q \
  --summary-file "$work/hmi.yaml" >"$work/hmi.out" 2>&1
hmi_rc=$?
wait $robot_pid
robot_rc=$?
set -e
trap - EXIT
[ $hmi_rc -eq 0 ] || { cat "$work/hmi.out"; fail "installed hmi_agent exited $hmi_rc"; }
[ $robot_rc -eq 0 ] || { cat "$work/robot.out"; fail "installed robot_agent exited $robot_rc"; }

value() { awk -v k="$2:" '$1 == k {print $2; exit}' "$1"; }
states=$(value "$work/hmi.yaml" robot_states_received)
used=$(value "$work/robot.yaml" used_by_loop)
hmi_session=$(awk '/^  session_id:/ {print $2; exit}' "$work/hmi.yaml")
robot_saw=$(awk '/^    session_id:/ {print $2; exit}' "$work/robot.yaml")
note "robot states received by the HMI: $states, commands used by the robot loop: $used"
# 5 s at 1 kHz / 833 Hz, minus discovery: well above 2000 each when the link works.
[ "${states:-0}" -ge 2000 ] || fail "HMI received only ${states:-0} RobotState samples"
[ "${used:-0}" -ge 2000 ] || fail "robot loop used only ${used:-0} commands"
[ "$hmi_session" = "$robot_saw" ] || fail "robot saw session $robot_saw, HMI sent $hmi_session"
