#pragma once
// Command line shared by both agents.
#include <optional>
#include <string>
#include <vector>

namespace satyrr::agent {

struct AgentOptions {
  std::string config_path;
  std::optional<int> domain_id;  // overrides dds.domain_id (tests give each their own)
  double duration_s = 0.0;       // 0: run until SIGINT/SIGTERM
  std::string summary_file;      // also write the exit summary (YAML) here
  std::string state_dir;  // folder for persistent state (e-stop latch); overrides the config's
  std::vector<std::string> overrides;  // --set key.path=value (applied to the config file)
  bool quiet = false;                  // no live status line
};

// Parses argv. On --help prints usage and returns 0 in `exit_code`; on a bad command line
// prints the error and sets exit_code to kExitConfigError. Otherwise exit_code is empty.
AgentOptions parse_agent_options(int argc, char** argv, const std::string& name,
                                 const std::string& description, const std::string& default_config,
                                 std::optional<int>& exit_code);

}  // namespace satyrr::agent
