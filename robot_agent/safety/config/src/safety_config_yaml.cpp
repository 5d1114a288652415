#include "satyrr/robot/safety/safety_config_yaml.hpp"

#include "satyrr/common/config_table_reader.hpp"

namespace satyrr::robot::safety {

SafetyConfig parse_safety_config(config::ConfigSection s) {
  SafetyConfig c;
  config::read_table(s, c);
  return config::validated(s, c);
}

}  // namespace satyrr::robot::safety
