// robot_agent: SATYRR's robot-side process. Thin main: parse, build, run.
#include <cstdio>

#include "robot_agent.hpp"
#include "satyrr/agent/guarded_main.hpp"
#include "satyrr/agent/process.hpp"
#include "satyrr/agent/security_gate.hpp"

int main(int argc, char** argv) {
  using namespace satyrr;
  agent::block_shutdown_signals();
  return agent::guarded_main("robot_agent", [&]() -> int {
    std::optional<int> early_exit;
    const auto options = agent::parse_agent_options(
        argc, argv, "robot_agent", "SATYRR robot agent: balance control and robot I/O over DDS",
        "/etc/satyrr/robot.yaml", early_exit);
    if (early_exit) return *early_exit;

    robot::RobotAgentConfig cfg;
    try {
      cfg = robot::load_robot_agent_config(options.config_path, options.overrides);
      if (options.domain_id) cfg.base.dds.domain_id = *options.domain_id;
    } catch (const config::ConfigError& e) {
      std::fprintf(stderr, "robot_agent: config error: %s\n", e.what());
      return agent::kExitConfigError;
    }
    agent::announce_security("robot_agent", cfg.base);
    robot::RobotAgent app(std::move(cfg), options);
    return app.run();
  });
}
