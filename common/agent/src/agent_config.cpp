#include "satyrr/agent/agent_config.hpp"

#include <filesystem>

#include "satyrr/common/realtime_config_yaml.hpp"
#include "satyrr/link/link_monitor_config_yaml.hpp"

namespace satyrr::agent {

LoopConfig parse_loop_config(config::ConfigSection s, double default_rate_hz) {
  LoopConfig c;
  c.rate_hz = s.number("rate_hz", default_rate_hz, config::Range::closed(1.0, 10000.0));
  c.status_rate_hz = s.number("status_rate_hz", c.status_rate_hz, config::Range::closed(0.2, 50.0));
  s.finish();
  return c;
}

AgentBaseConfig parse_agent_base_config(config::ConfigSection& root, double default_rate_hz) {
  AgentBaseConfig c;
  c.loop = parse_loop_config(root.section("loop"), default_rate_hz);
  c.realtime = parse_realtime_config(root.section("realtime"));
  c.dds = dds::parse_dds_config(root.section("dds"), config_dir_of(root.file()));
  c.link = link::parse_link_monitor_config(root.section("link"));
  c.dds.security = dds::parse_security_config(root.section("security"), config_dir_of(root.file()));
  c.recording = parse_recording_config(root.section("recording"), config_dir_of(root.file()));
  return c;
}

std::string config_dir_of(const std::string& path) {
  const auto parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

}  // namespace satyrr::agent
