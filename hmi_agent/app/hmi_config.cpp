#include "hmi_config.hpp"

namespace satyrr::hmi {

HmiAgentConfig load_hmi_agent_config(const std::string& path) {
  auto root = config::ConfigSection::load_file(path);
  HmiAgentConfig c;
  c.base = agent::parse_agent_base_config(root, 1000.0);
  c.script = parse_scripted_profile(root.section("script"));
  root.finish();
  return c;
}

}  // namespace satyrr::hmi
