#include "satyrr/robot/sim/sim_config_yaml.hpp"

#include "satyrr/common/config_table_reader.hpp"

namespace satyrr::robot::sim {

SimConfig parse_sim_config(config::ConfigSection s, const control::RobotModel& model) {
  SimConfig c = default_sim_config(model);
  config::read_table(s, c);
  return config::validated(s, c);
}

}  // namespace satyrr::robot::sim
