#!/bin/bash
# The main job: robot_agent and hmi_agent on this machine over Fast DDS (loopback profile),
# with simulated hardware, and the live web monitor (satyrr_monitor); the HMI's live status
# line, then both agents' summaries. The run is recorded (satyrr_record: every topic, a bag in
# rosbag2's sqlite3 layout) and plotted (satyrr_plot); the script prints where the bag, the
# plots and the monitor are.
#   deploy/run-demo.sh [duration_s]      (default 20; Ctrl-C stops early)
#   SATYRR_MONITOR_PORT=8080             the monitor's port (on 127.0.0.1)
set -euo pipefail
cd "$(dirname "$0")/.."
duration=${1:-20}
deploy/build.sh
log_dir=$(mktemp -d /tmp/satyrr-demo-XXXXXX)
domain=$(( 10 + RANDOM % 200 ))
bag="$log_dir/bag"
build/recorder/tools/satyrr_record --out "$bag" --profiles deploy/dds/satyrr_profiles.xml --domain-id "$domain" \
  --summary-file "$log_dir/record_summary.yaml" >"$log_dir/record.log" 2>&1 &
recorder=$!
build/robot_agent/robot_agent -c deploy/config/robot.yaml --domain-id "$domain" -q --state-dir "$log_dir" \
  --summary-file "$log_dir/robot_summary.yaml" >"$log_dir/robot.log" 2>&1 &
robot=$!
monitor_port=${SATYRR_MONITOR_PORT:-8080}
build/monitor/satyrr_monitor -c deploy/config/monitor.yaml --domain-id "$domain" --port "$monitor_port" \
  >"$log_dir/monitor.log" 2>&1 &
monitor=$!
trap 'kill -TERM $robot $recorder $monitor 2>/dev/null || true' EXIT
trap 'true' INT   # Ctrl-C reaches hmi_agent, which stops cleanly; the script goes on
echo "satyrr demo: robot_agent (pid $robot) and hmi_agent on DDS domain $domain for ${duration} s; logs in $log_dir"
echo "satyrr demo: live monitor at http://127.0.0.1:$monitor_port/ (satyrr_monitor pid $monitor; log $log_dir/monitor.log)"
set +e
build/hmi_agent/hmi_agent -c deploy/config/hmi.yaml --domain-id "$domain" --duration "$duration" \
  --summary-file "$log_dir/hmi_summary.yaml"
hmi_rc=$?
kill -TERM "$robot" 2>/dev/null
wait "$robot"
robot_rc=$?
kill -INT "$recorder" 2>/dev/null
wait "$recorder"
record_rc=$?
kill -TERM "$monitor" 2>/dev/null
wait "$monitor" 2>/dev/null
set -e
trap - EXIT
echo
cat "$log_dir/robot_summary.yaml" 2>/dev/null || { echo "robot_agent log:"; cat "$log_dir/robot.log"; }
echo "satyrr demo: hmi_agent exit $hmi_rc, robot_agent exit $robot_rc, satyrr_record exit $record_rc"
if [ "$record_rc" -eq 0 ]; then
  build/recorder/tools/satyrr_bag info "$bag" | head -n 3
  if build/recorder/tools/satyrr_plot "$bag" --out "$log_dir/plots" >/dev/null; then
    echo "satyrr demo: bag $bag (satyrr_bag info/export/replay), plots in $log_dir/plots"
  else
    echo "satyrr demo: bag $bag; satyrr_plot failed (python3-matplotlib installed?)"
  fi
else
  echo "satyrr demo: recording failed, see $log_dir/record.log"
fi
[ "$hmi_rc" -eq 0 ] && [ "$robot_rc" -eq 0 ]
