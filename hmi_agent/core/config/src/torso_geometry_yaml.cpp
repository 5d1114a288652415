#include "satyrr/common/config_table_reader.hpp"
#include "satyrr/hmi/hmi_config_yaml.hpp"

namespace satyrr::hmi {

TorsoGeometry parse_torso_geometry(config::ConfigSection s) {
  TorsoGeometry g;
  config::read_table(s, g);
  return config::validated(s, g);
}

}  // namespace satyrr::hmi
