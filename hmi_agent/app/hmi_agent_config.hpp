#pragma once
// hmi_agent's configuration file (deploy/config/hmi.yaml).
#include <string>
#include <vector>

#include "satyrr/agent/agent_config.hpp"
#include "satyrr/hmi/loop/hmi_loop.hpp"
#include "satyrr/hmi/loop/scripted_profile.hpp"
#include "satyrr/hmi_io/hmi_setup.hpp"
#include "satyrr/hmi_sim/operator_model.hpp"

namespace satyrr::hmi {

struct HmiAgentConfig {
  agent::AgentBaseConfig base;
  InputKind input = InputKind::kDevices;
  ScriptedProfile script;    // input: scripted
  std::string devices_file;  // input: devices (force plate, torso actuators, backends)
  std::string pilot_file;    // input: devices (pilot profile: mapping and gains)
  hmi_io::HmiSetup setup;    // loaded from the two files above
  OperatorConfig op;
  hmi_sim::OperatorGoalConfig goal;  // simulated operator driving to a mark (sim backend)
};

// Throws config::ConfigError naming file, line and key.
HmiAgentConfig load_hmi_agent_config(const std::string& path,
                                     const std::vector<std::string>& overrides = {});

}  // namespace satyrr::hmi
