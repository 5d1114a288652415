#pragma once
// The `sim:` section of robot_model.yaml -> SimConfig (satyrr/robot/sim/sim_config.hpp).
#include "satyrr/common/config_reader.hpp"
#include "satyrr/robot/sim/sim_config.hpp"

namespace satyrr::robot::sim {

// Reads the `sim:` section; the plant starts from `model` and applies the scales.
SimConfig parse_sim_config(config::ConfigSection section, const control::RobotModel& model);

}  // namespace satyrr::robot::sim
