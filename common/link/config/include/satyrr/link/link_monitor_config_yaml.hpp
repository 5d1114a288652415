#pragma once
// The `link:` section of an agent config -> LinkMonitorConfig
// (satyrr/link/link_monitor_config.hpp).
#include "satyrr/common/config_reader.hpp"
#include "satyrr/link/link_monitor_config.hpp"

namespace satyrr::link {

// Validates ranges (window_s > 0, 1 <= sub_windows <= 64, replay_window a power of two in
// [64, 65536], publish_period_s in (0, window_s], ...) and calls finish(). Throws ConfigError.
LinkMonitorConfig parse_link_monitor_config(config::ConfigSection s);

}  // namespace satyrr::link
