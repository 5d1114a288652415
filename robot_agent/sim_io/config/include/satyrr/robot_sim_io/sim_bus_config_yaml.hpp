#pragma once
// A `sim_bus:` section -> SimBusConfig (satyrr/robot_sim_io/sim_bus_config.hpp). Unknown keys
// are errors; probabilities in [0, 1).
#include "satyrr/common/config_reader.hpp"
#include "satyrr/robot_sim_io/sim_bus_config.hpp"

namespace satyrr::robot_sim_io {

SimBusConfig parse_sim_bus_config(config::ConfigSection s);

}  // namespace satyrr::robot_sim_io
