#pragma once
// The `realtime:` section of an agent config -> RealtimeConfig.
#include "satyrr/common/config_reader.hpp"
#include "satyrr/common/realtime_config.hpp"

namespace satyrr {

RealtimeConfig parse_realtime_config(config::ConfigSection s);

}  // namespace satyrr
