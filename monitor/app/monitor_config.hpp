#pragma once
// satyrr_monitor's YAML config (deploy/config/monitor.yaml): the DDS participant (`dds:` as
// the agents have it), DDS Security (`security:`, the "monitor" identity of
// deploy/security/satyrr-pki) and the web server (`http:`).
#include <string>
#include <vector>

#include "satyrr/dds/dds_config.hpp"

namespace satyrr::monitor {

struct HttpConfig {
  std::string address = "127.0.0.1";  // IPv4 address to listen on (0.0.0.0: every interface)
  int port = 8080;
  double push_rate_hz = 20.0;  // server-sent events per second and browser
  std::string dygraphs_dir = "/usr/share/javascript/dygraphs";  // Debian's libjs-dygraphs
};

struct MonitorConfig {
  dds::DdsConfig dds;
  HttpConfig http;
};

// ConfigError (file:line: key) on an unknown key or a bad value.
MonitorConfig load_monitor_config(const std::string& path,
                                  const std::vector<std::string>& overrides);

}  // namespace satyrr::monitor
