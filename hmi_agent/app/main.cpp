// hmi_agent: SATYRR's operator-side process. Thin main: parse, build, run.
#include <cstdio>

#include "hmi_agent.hpp"
#include "satyrr/agent/guarded_main.hpp"
#include "satyrr/agent/process.hpp"
#include "satyrr/agent/security_gate.hpp"

int main(int argc, char** argv) {
  using namespace satyrr;
  agent::block_shutdown_signals();
  return agent::guarded_main("hmi_agent", [&]() -> int {
    std::optional<int> early_exit;
    const auto options = agent::parse_agent_options(
        argc, argv, "hmi_agent",
        "SATYRR HMI agent: operator interface and motion mappings over DDS", "/etc/satyrr/hmi.yaml",
        early_exit);
    if (early_exit) return *early_exit;

    hmi::HmiAgentConfig cfg;
    try {
      cfg = hmi::load_hmi_agent_config(options.config_path, options.overrides);
      if (options.domain_id) cfg.base.dds.domain_id = *options.domain_id;
    } catch (const config::ConfigError& e) {
      std::fprintf(stderr, "hmi_agent: config error: %s\n", e.what());
      return agent::kExitConfigError;
    }
    agent::announce_security("hmi_agent", cfg.base);
    hmi::HmiAgent app(std::move(cfg), options);
    return app.run();
  });
}
