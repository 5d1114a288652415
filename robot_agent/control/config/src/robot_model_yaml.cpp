#include "satyrr/robot/control/robot_model_yaml.hpp"

#include "satyrr/common/config_table_reader.hpp"

namespace satyrr::robot::control {

RobotModel parse_robot_model(config::ConfigSection s) {
  RobotModel m;
  config::read_table(s, m);
  return config::validated(s, m);
}

}  // namespace satyrr::robot::control
