#include "satyrr/agent/options.hpp"

#include <CLI/CLI.hpp>

#include "satyrr/agent/process.hpp"

namespace satyrr::agent {

AgentOptions parse_agent_options(int argc, char** argv, const std::string& name,
                                 const std::string& description, const std::string& default_config,
                                 std::optional<int>& exit_code) {
  AgentOptions o;
  o.config_path = default_config;
  CLI::App app(description, name);
  app.add_option("-c,--config", o.config_path, "YAML config file")->capture_default_str();
  app.add_option("--domain-id", o.domain_id, "DDS domain id (overrides dds.domain_id)")
      ->check(CLI::Range(0, 232));
  app.add_option("--duration", o.duration_s,
                 "stop after this many seconds (0: run until SIGINT/SIGTERM)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--summary-file", o.summary_file,
                 "also write the exit summary (YAML) to this file");
  app.add_option("--state-dir", o.state_dir,
                 "folder for persistent state such as the e-stop latch");
  app.add_option("--set", o.overrides,
                 "override a config value: key.path=value (YAML), repeatable");
  app.add_flag("-q,--quiet", o.quiet, "no live status line");
  app.footer(
      "Exit status: 0 clean shutdown, 1 setup or runtime error, 2 bad command line or config\n"
      "(nothing was started), 3 ended in a fault state.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    exit_code = app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    exit_code = kExitConfigError;
  }
  return o;
}

}  // namespace satyrr::agent
