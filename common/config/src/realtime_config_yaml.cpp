#include "satyrr/common/realtime_config_yaml.hpp"

#include "satyrr/common/config_table_reader.hpp"

namespace satyrr {

RealtimeConfig parse_realtime_config(config::ConfigSection s) {
  RealtimeConfig c;
  config::read_table(s, c);
  return config::validated(s, c);
}

}  // namespace satyrr
