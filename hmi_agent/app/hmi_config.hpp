#pragma once
// hmi_agent's configuration file (deploy/config/hmi.yaml).
#include <string>

#include "satyrr/agent/agent_config.hpp"
#include "scripted_profile.hpp"

namespace satyrr::hmi {

struct HmiAgentConfig {
  agent::AgentBaseConfig base;
  ScriptedProfile script;
};

// Throws config::ConfigError naming file, line and key.
HmiAgentConfig load_hmi_agent_config(const std::string& path);

}  // namespace satyrr::hmi
