#!/bin/bash
# colcon builds the wire's ROS 2 interface package as a ROS 2 workspace would, here with
# Debian's ament and rosidl (no ROS distribution), then a package that uses it:
#   colcon_build_test.sh <package dir> <consumer package dir> <work dir>
# Checks: both packages build and install; every msg/<Type>.msg has its generated C and C++
# headers (<type>.h, <type>.hpp) installed; the consumer links the C, C++ and introspection
# libraries and runs; its introspection lists RobotState's fields as rosidl's parser reads
# them from the .msg. Exit 77 (CTest skip) only when colcon itself is not installed.
set -euo pipefail
pkg=$1 consumer=$2 work=$3
# Debian's python3 (rosidl, ament, colcon's modules), never a pyenv one earlier on PATH.
export PATH=/usr/bin:/bin:/usr/sbin:/sbin
unset PYTHONPATH AMENT_PREFIX_PATH CMAKE_PREFIX_PATH COLCON_PREFIX_PATH
if ! command -v colcon >/dev/null; then
  echo "SKIP: colcon is not installed (deploy/install-deps.sh installs colcon, python3-colcon-cmake, ament-cmake and rosidl)"
  exit 77
fi
name=$(basename "$pkg")
rm -rf "$work"
mkdir -p "$work/src"
cp -r "$pkg" "$work/src/$name"
# The consumer is written for satyrr_v2_msgs: renamed to this major's package.
cp -r "$consumer" "$work/src/consumer"
sed -i "s/satyrr_v2_msgs/$name/g" "$work"/src/consumer/*
cd "$work"
if ! colcon build --event-handlers console_direct+ --cmake-args -G Ninja >colcon.log 2>&1; then
  tail -n 80 colcon.log
  echo "FAIL: colcon build of $name (log above, $work/log)"
  exit 1
fi
grep -E '^(Finished|Summary)' colcon.log

fail=0
n=0
for msg in "$pkg"/msg/*.msg; do
  type=$(basename "$msg" .msg)
  snake=$(echo "$type" | sed -E 's/([a-z0-9])([A-Z])/\1_\2/g' | tr 'A-Z' 'a-z')
  for ext in h hpp; do
    h="install/$name/include/$name/$name/msg/$snake.$ext"
    if [ -f "$h" ]; then
      n=$((n + 1))
    else
      echo "FAIL: no generated header $h for $type"
      fail=1
    fi
  done
done
echo "generated headers installed: $n"

consumer_bin=install/${name}_consumer/lib/${name}_consumer/consumer
lib_path="$work/install/$name/lib"
if ! LD_LIBRARY_PATH="$lib_path" "$consumer_bin" >introspected.txt; then
  echo "FAIL: the consumer of $name did not run"
  exit 1
fi
/usr/bin/python3 - "$pkg/msg/RobotState.msg" "$name" >msg_fields.txt <<'PY'
import sys
from rosidl_adapter.parser import parse_message_file
for f in parse_message_file(sys.argv[2], sys.argv[1]).fields:
    print(f.name)
PY
if ! diff msg_fields.txt introspected.txt; then
  echo "FAIL: RobotState's introspected members differ from RobotState.msg's fields (diff above)"
  fail=1
else
  echo "RobotState: $(wc -l <introspected.txt) members, as in the .msg"
fi
exit $fail
