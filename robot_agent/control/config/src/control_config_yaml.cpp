#include "satyrr/robot/control/control_config_yaml.hpp"

#include "satyrr/common/config_table_reader.hpp"

namespace satyrr::robot::control {

ControlConfig parse_control_config(config::ConfigSection s, const RobotModel& model) {
  ControlConfig c = default_control_config(model);
  config::read_table(s, c);
  return config::validated(s, c);
}

}  // namespace satyrr::robot::control
