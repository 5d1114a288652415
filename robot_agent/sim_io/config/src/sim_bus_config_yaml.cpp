#include "satyrr/robot_sim_io/sim_bus_config_yaml.hpp"

#include "satyrr/common/config_table_reader.hpp"

namespace satyrr::robot_sim_io {

SimBusConfig parse_sim_bus_config(config::ConfigSection s) {
  SimBusConfig c;
  config::read_table(s, c);
  return config::validated(s, c);
}

}  // namespace satyrr::robot_sim_io
