#pragma once
// Sections every agent config has: loop, realtime, dds, link, security, recording.
#include <string>

#include "satyrr/agent/recording_config.hpp"
#include "satyrr/common/config_reader.hpp"
#include "satyrr/common/realtime_config.hpp"
#include "satyrr/dds/dds_config.hpp"
#include "satyrr/link/link_monitor_config.hpp"

namespace satyrr::agent {

struct LoopConfig {
  double rate_hz = 1000.0;
  double status_rate_hz = 5.0;  // status line and LinkStats
};

struct AgentBaseConfig {
  LoopConfig loop;
  RealtimeConfig realtime;
  dds::DdsConfig dds;
  link::LinkMonitorConfig link;
  RecordingConfig recording;  // `recording:` (default off)
  // Set by enforce_security (security_gate.hpp): the warning of a start without DDS Security
  // where it is required (security.allow_insecure: true); empty otherwise.
  std::string insecure_warning;
};

LoopConfig parse_loop_config(config::ConfigSection s, double default_rate_hz);
// Reads `loop`, `realtime`, `dds`, `link`, `security` and `recording` (into dds.security) from the
// top-level section `root`.
AgentBaseConfig parse_agent_base_config(config::ConfigSection& root, double default_rate_hz);
// Folder of a config file, for relative paths inside it.
std::string config_dir_of(const std::string& path);

}  // namespace satyrr::agent
