#!/bin/bash
# The shipped discovery-server profiles work: with Fast DDS's discovery server
# (fast-discovery-server, started from the satyrr_ds_server profile) both agents, using
# satyrr_ds_client_robot / satyrr_ds_client_hmi, discover each other and exchange commands
# and states; without the server they find nothing (so discovery really went through it).
# The profiles' server address and port are rewritten to 127.0.0.1:PORT on a copy.
#   discovery_server_test.sh ROBOT_AGENT HMI_AGENT PROFILES_XML WORK_DIR PORT
source "$(dirname "$0")/lib.sh"
robot="$1"; hmi="$2"; profiles="$3"; work="$4"; port="$5"
if ! command -v fast-discovery-server >/dev/null; then
  echo "SKIP: fast-discovery-server not installed (deploy/install-deps.sh installs fastdds-tools)"
  exit 77
fi
rm -rf "$work"; mkdir -p "$work"
n=$(grep -c '<address>10.10.0.1</address><port>11811</port>' "$profiles")
[ "$n" -eq 3 ] || fail "expected the server locator 10.10.0.1:11811 in 3 profiles, found $n"
sed "s#<address>10.10.0.1</address><port>11811</port>#<address>127.0.0.1</address><port>$port</port>#" \
  "$profiles" > "$work/profiles.xml"
# The shipped configs, with the discovery-server client profiles set on the command line.
config_dir="$(cd "$(dirname "$profiles")/../config" && pwd)"
# The ds_client profiles reach other computers: without certificates DDS Security must be
# waived explicitly (else exit 2).
common=(--set realtime.sched_fifo_priority=0 --set realtime.dds_sched_fifo_priority=0 --set realtime.lock_memory=false --set dds.domain_id=0
        --set "dds.profiles_file=$work/profiles.xml" --set security.allow_insecure=true)

server_pid=
cleanup() { [ -z "$server_pid" ] || kill "$server_pid" 2>/dev/null || true; }
trap cleanup EXIT

run_pair() {  # run_pair TAG -> prints "states used"
  local tag="$1"
  "$robot" -c "$config_dir/robot.yaml" "${common[@]}" --set dds.participant_profile=satyrr_ds_client_robot \
    --state-dir "$work" --duration 10 -q --summary-file "$work/$tag-robot.yaml" >"$work/$tag-robot.out" 2>&1 &
  local rpid=$!
  "$hmi" -c "$config_dir/hmi.yaml" "${common[@]}" --set dds.participant_profile=satyrr_ds_client_hmi \
    --duration 8 -q --summary-file "$work/$tag-hmi.yaml" >"$work/$tag-hmi.out" 2>&1 \
    || { cat "$work/$tag-hmi.out"; fail "$tag: hmi_agent failed"; }
  wait $rpid || { cat "$work/$tag-robot.out"; fail "$tag: robot_agent failed"; }
  echo "$(awk '$1 == "robot_states_received:" {print $2}' "$work/$tag-hmi.yaml")" \
       "$(awk '$1 == "used_by_loop:" {print $2}' "$work/$tag-robot.yaml")"
}

read -r states used < <(run_pair no_server)
note "without the server: HMI received $states states, robot used $used commands"
[ "${states:-0}" -eq 0 ] && [ "${used:-0}" -eq 0 ] || fail "agents found each other without the discovery server"

fast-discovery-server -x "satyrr_ds_server@$work/profiles.xml" >"$work/server.out" 2>&1 &
server_pid=$!
sleep 1
kill -0 "$server_pid" 2>/dev/null || { cat "$work/server.out"; fail "fast-discovery-server did not start from satyrr_ds_server"; }
read -r states used < <(run_pair with_server)
note "with the server: HMI received $states states, robot used $used commands"
# 8 s of HMI: discovery through the server takes seconds on a loaded host, 1500 of ~8000 steps.
[ "${states:-0}" -ge 1500 ] || fail "through the discovery server the HMI received only ${states:-0} states"
[ "${used:-0}" -ge 1500 ] || fail "through the discovery server the robot used only ${used:-0} commands"
