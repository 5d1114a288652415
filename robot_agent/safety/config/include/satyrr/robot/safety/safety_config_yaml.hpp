#pragma once
// The `safety:` section of robot.yaml -> SafetyConfig (satyrr/robot/safety/safety_config.hpp).
// The keys, ranges and reasons are the field table in safety_config.hpp.
#include "satyrr/common/config_reader.hpp"
#include "satyrr/robot/safety/safety_config.hpp"

namespace satyrr::robot::safety {

// Validates ranges and cross-field consistency; throws config::ConfigError naming
// file:line: key. Calls finish() on every section it reads.
SafetyConfig parse_safety_config(config::ConfigSection s);

}  // namespace satyrr::robot::safety
