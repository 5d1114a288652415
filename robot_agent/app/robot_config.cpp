#include "robot_config.hpp"

namespace satyrr::robot {

RobotAgentConfig load_robot_agent_config(const std::string& path) {
  auto root = config::ConfigSection::load_file(path);
  RobotAgentConfig c;
  c.base = agent::parse_agent_base_config(root, 833.0);
  root.finish();
  return c;
}

}  // namespace satyrr::robot
