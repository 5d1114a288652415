#!/bin/sh
# Counts, per config, the places its limits are written (issue 24 item 1, "each config fact
# once"): in the config's files (header, YAML parser, validate()), every `Range::` literal (and
# Range{...} / {lo, hi, incl, incl} literal) and
# every integer limit (a reader's integer()/integers() call, a table's v.integer(), a
# FieldCheck integer range). A fact written once is one place; before the field tables each
# was written in the parser and again in validate().
#
#   tools/config_fact_count.sh [REV]     REV: a git revision (e.g. main); default the work tree
#
# Output: config, Range:: literals, integer limits, total. Statements are joined up to their
# `;` first, so a call split over lines counts once.
set -eu
rev=${1:-}
cd "$(git rev-parse --show-toplevel)"

show() {  # the file at REV (or in the work tree); nothing when it does not exist there
  if [ -n "$rev" ]; then git show "$rev:$1" 2>/dev/null || true; else cat "$1" 2>/dev/null || true; fi
}

count() {  # name files...
  name=$1
  shift
  for f in "$@"; do show "$f"; echo; done | awk -v name="$name" '
    { sub(/\/\/.*/, "") }                      # comments do not count
    { stmt = stmt " " $0 }
    /;/ || /\{ *$/ || /^ *\} *$/ {
      n = gsub(/Range::|Range *[A-Za-z_]* *\{|[(,] *\{ *-?[0-9.]+, *[-0-9.A-Za-z_:]+, *(true|false)/, "&", stmt)
      ranges += n
      if (stmt ~ /[.>](integers?)\(/) ints++
      else if (n == 0 && stmt ~ /\.range\("[^"]*", *[^,]+, *[-0-9A-Za-z_:{}]+, *[-0-9A-Za-z_:<> ]+\)/) ints++
      stmt = ""
    }
    END { printf "%-22s %5d %5d %5d\n", name, ranges, ints, ranges + ints }'
}

r=robot_agent
h=hmi_agent/core
printf "%-22s %5s %5s %5s\n" config range int total
count safety $r/safety/include/satyrr/robot/safety/safety_config.hpp \
  $r/safety/config/src/safety_config_yaml.cpp $r/safety/src/safety_config.cpp
count control $r/control/include/satyrr/robot/control/control_config.hpp \
  $r/control/config/src/control_config_yaml.cpp $r/control/src/control_config.cpp \
  $r/control/include/satyrr/robot/control/disturbance_observer.hpp \
  $r/control/src/disturbance_observer.cpp
count robot_model $r/control/include/satyrr/robot/control/robot_model.hpp \
  $r/control/config/src/robot_model_yaml.cpp $r/control/src/robot_model.cpp
count sim $r/sim/include/satyrr/robot/sim/sim_config.hpp \
  $r/sim/config/src/sim_config_yaml.cpp $r/sim/src/sim_config.cpp
count robot_io $r/io/include/satyrr/robot_io/robot_io_config.hpp $r/io/src/robot_io_config.cpp
count sim_bus $r/sim_io/include/satyrr/robot_sim_io/sim_bus_config.hpp \
  $r/sim_io/config/src/sim_bus_config_yaml.cpp $r/sim_io/src/sim_bus_config.cpp
count force_plate $h/include/satyrr/hmi/force_plate.hpp $h/config/src/force_plate_yaml.cpp \
  $h/src/force_plate.cpp
count piecewise_mapping $h/include/satyrr/hmi/piecewise_mapping.hpp \
  $h/config/src/piecewise_mapping_yaml.cpp $h/src/piecewise_mapping.cpp
count pilot_profile $h/include/satyrr/hmi/pilot_profile.hpp $h/config/src/pilot_profile_yaml.cpp \
  $h/src/pilot_profile.cpp
count force_feedback $h/include/satyrr/hmi/force_feedback_renderer.hpp \
  $h/config/src/force_feedback_yaml.cpp $h/src/force_feedback_renderer.cpp
count torso_kinematics $h/include/satyrr/hmi/torso_kinematics.hpp \
  $h/config/src/torso_geometry_yaml.cpp $h/src/torso_kinematics.cpp
count hmi_config $h/include/satyrr/hmi/hmi_config.hpp $h/src/hmi_config.cpp \
  $h/config/src/hmi_config_yaml.cpp \
  hmi_agent/app/hmi_config.cpp
count link common/link/include/satyrr/link/link_monitor_config.hpp \
  common/link/config/src/link_monitor_config_yaml.cpp common/link/src/link_monitor_config.cpp
count realtime common/include/satyrr/common/realtime_config.hpp \
  common/config/src/realtime_config_yaml.cpp common/src/realtime_config.cpp
count recording common/agent/include/satyrr/agent/recording_config.hpp \
  common/agent/src/recording_config.cpp
e=experiment/core
count experiment experiment/config/src/experiment_config_yaml.cpp \
  $e/include/satyrr/experiment/harness_config.hpp $e/src/harness_config.cpp \
  $e/include/satyrr/experiment/pilot_model.hpp $e/src/pilot_model.cpp \
  $e/include/satyrr/experiment/path_planner.hpp \
  $e/include/satyrr/experiment/transport_model.hpp $e/src/transport_model.cpp \
  $e/include/satyrr/experiment/course.hpp $e/src/course.cpp
