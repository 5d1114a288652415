#pragma once
// robot_agent's configuration file (deploy/config/robot.yaml).
#include <string>

#include "satyrr/agent/agent_config.hpp"

namespace satyrr::robot {

struct RobotAgentConfig {
  agent::AgentBaseConfig base;
};

// Throws config::ConfigError naming file, line and key.
RobotAgentConfig load_robot_agent_config(const std::string& path);

}  // namespace satyrr::robot
