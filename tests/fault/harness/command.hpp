#pragma once
// Run a helper program (ip, nft, tc) to completion and capture what it printed.
#include <string>
#include <vector>

namespace satyrr::fault {

struct CommandResult {
  int status = -1;     // exit status, 128+signal when killed
  std::string output;  // stdout and stderr together
};

CommandResult run_command(const std::vector<std::string>& argv, const std::string& stdin_text = "");
// Throws std::runtime_error naming the command and its output when it does not exit 0.
std::string run_checked(const std::vector<std::string>& argv, const std::string& stdin_text = "");
// `ip netns exec NS argv...`
std::vector<std::string> in_netns(const std::string& ns, std::vector<std::string> argv);

}  // namespace satyrr::fault

namespace satyrr::fault {
// Absolute path of iproute2's `ip` (children are started with posix_spawn, no PATH search).
std::string ip_program();
std::string nsenter_program();
}  // namespace satyrr::fault
