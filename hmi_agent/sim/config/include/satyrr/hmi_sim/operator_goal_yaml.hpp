#pragma once
// The simulated operator's goal (operator_model.hpp) from YAML (the HMI config's `goal:`).
#include "satyrr/common/config_reader.hpp"
#include "satyrr/hmi_sim/operator_model.hpp"

namespace satyrr::hmi_sim {

OperatorGoalConfig parse_operator_goal_config(config::ConfigSection s);

}  // namespace satyrr::hmi_sim
