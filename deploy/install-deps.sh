#!/bin/bash
# Installs, from Debian's archive only, exactly the packages this project needs that are
# missing; does nothing when all are present (idempotent). Run as root (or with sudo).
#   deploy/install-deps.sh            build + test dependencies
set -euo pipefail

packages=(
  # build
  g++ cmake ninja-build pkg-config git
  libfastrtps-dev fastddsgen libeigen3-dev libyaml-cpp-dev libcli11-dev libsystemd-dev
  # DDS Security: certificate dates via libcrypto (libssl-dev), the PKI tool and its tests (openssl)
  libssl-dev openssl
  # tests
  libgtest-dev libgmock-dev
  # whole-system and network-fault tests (namespaces, veth, nftables, NFQUEUE)
  iproute2 nftables iptables libnetfilter-queue-dev procps
  # SocketCAN tests inside a user-mode-linux guest (guest packages are fetched with
  # apt-get download by the test harness, not installed) and packaging checks
  cpio dpkg-dev file systemd
  # deployment tests: Fast DDS discovery server (fast-discovery-server)
  fastdds-tools
  # interoperability test: a CycloneDDS C client built with idlc from idl/ (tests/interop),
  # and ddsperf for hand checks
  cyclonedds-dev cyclonedds-tools
  # the live web monitor (satyrr_monitor): cpp-httplib, Debian's dygraphs for the charts,
  # and headless Chromium for its browser test (driven over the DevTools protocol by a
  # python3 standard-library script: nothing from npm)
  libcpp-httplib-dev libjs-dygraphs chromium
  # real-time robustness: loads both cores at normal priority (the stress loopback test and
  # dds_pingpong_bench's loaded runs)
  stress-ng
  # recording (recorder/): bags are SQLite databases (satyrr_record, satyrr_bag); their plots
  # (satyrr_plot) use matplotlib
  libsqlite3-dev python3-matplotlib
  # the MuJoCo contact plant (robot_agent/sim_mujoco, devices.sim_plant: mujoco): Debian's
  # MuJoCo 2.2, headless (models are loaded and stepped without GL)
  libmujoco-dev
  # ... whose CMake config (mujocoConfig.cmake) calls find_dependency(OpenGL) although the
  # plant never renders: without GL's development files `find_package(mujoco)` fails on a
  # fresh Debian 12 (Could NOT find OpenGL: OPENGL_opengl_LIBRARY OPENGL_glx_LIBRARY
  # OPENGL_INCLUDE_DIR; found by ../shared/tools/fresh-debian-check)
  libgl-dev libopengl-dev
  # the wire's types are the ROS 2 interface package ros2/satyrr_v<major>_msgs: its .msg files
  # are read by rosidl's own parser (python3-rosidl) into the IDL fastddsgen and idlc compile
  python3-rosidl
  # ... whose command line (rosidl_cli, rosidl_parse_test) imports yaml without depending on it
  python3-yaml
  # ROS 2 conformance (tests/ros2_conformance): colcon builds that package as a ROS 2 workspace
  # would (colcon-ros reads package.xml, colcon-cmake runs CMake), with Debian's ament and
  # rosidl generators: C and C++ code and the introspection typesupports (Debian 12 has no
  # rosidl_default_generators; the package's CMakeLists.txt names these directly)
  colcon python3-colcon-cmake python3-colcon-ros ament-cmake rosidl-cmake rosidl-generator-c-cpp
  librosidl-typesupport-introspection-c-cpp-dev
  # style, enforced by the test command: the formatter (tests/style, deploy/format.sh)
  clang-format
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# Node.js and npm for tests/ros2_conformance (Foxglove's ROS 2 readers, npm ci of a committed
# lock file into the build tree): Debian's nodejs and npm only when `node` / `npm` are missing.
# A node already installed (e.g. NodeSource's nodejs, which bundles npm and conflicts with
# Debian's npm package) is used as it is, never replaced.
if ! command -v node >/dev/null; then
  missing+=(nodejs)
  command -v npm >/dev/null || missing+=(npm)
elif ! command -v npm >/dev/null; then
  if dpkg-query -W -f='${Version}' nodejs 2>/dev/null | grep -q nodesource; then
    echo "install-deps: node is NodeSource's ($(command -v node)) but npm is missing; Debian's npm" \
         "conflicts with it: reinstall NodeSource's nodejs (it bundles npm)" >&2
    exit 1
  fi
  missing+=(npm)
fi

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present (and node, npm)"
  exit 0
fi

as_root=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  as_root=(sudo)
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
