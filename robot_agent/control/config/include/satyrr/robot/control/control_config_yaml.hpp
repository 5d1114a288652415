#pragma once
// The `control:` section of robot_model.yaml -> ControlConfig
// (satyrr/robot/control/control_config.hpp).
#include "satyrr/common/config_reader.hpp"
#include "satyrr/robot/control/control_config.hpp"

namespace satyrr::robot::control {

// Reads the `control:` section for the given model. Throws ConfigError (file:line: key).
ControlConfig parse_control_config(config::ConfigSection section, const RobotModel& model);

}  // namespace satyrr::robot::control
