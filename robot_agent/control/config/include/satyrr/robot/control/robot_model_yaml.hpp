#pragma once
// The `model:` section of robot_model.yaml -> RobotModel (satyrr/robot/control/robot_model.hpp).
#include "satyrr/common/config_reader.hpp"
#include "satyrr/robot/control/robot_model.hpp"

namespace satyrr::robot::control {

// Reads and validates the `model:` section. Throws ConfigError.
RobotModel parse_robot_model(config::ConfigSection section);

}  // namespace satyrr::robot::control
