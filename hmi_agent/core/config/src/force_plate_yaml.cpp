#include "satyrr/common/config_table_reader.hpp"
#include "satyrr/hmi/hmi_config_yaml.hpp"

namespace satyrr::hmi {

// Refuses a singular / ill-conditioned geometry with the file, line and key (check_rules);
// the cells' axes are normalised after reading.
ForcePlateConfig parse_force_plate(config::ConfigSection s) {
  ForcePlateConfig c;
  config::read_table(s, c);
  for (auto& cell : c.cells) cell.axis.normalize();
  return config::validated(s, c);
}

}  // namespace satyrr::hmi
