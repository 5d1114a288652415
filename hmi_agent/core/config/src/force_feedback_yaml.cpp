#include "satyrr/common/config_table_reader.hpp"
#include "satyrr/hmi/hmi_config_yaml.hpp"

namespace satyrr::hmi {

ForceFeedbackConfig parse_force_feedback(config::ConfigSection s) {
  ForceFeedbackConfig c;
  config::read_table(s, c);
  return config::validated(s, c);
}

}  // namespace satyrr::hmi
