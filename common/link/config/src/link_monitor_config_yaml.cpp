#include "satyrr/link/link_monitor_config_yaml.hpp"

#include "satyrr/common/config_table_reader.hpp"

namespace satyrr::link {

LinkMonitorConfig parse_link_monitor_config(config::ConfigSection s) {
  LinkMonitorConfig c;
  config::read_table(s, c);
  return config::validated(s, c);
}

}  // namespace satyrr::link
