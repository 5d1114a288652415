#pragma once
// `satyrr_bag replay BAG`: plays one recorded HMI session's TeleopCommand stream (and its
// OperatorControl samples, which carry the e-stop) into a simulated robot agent at the
// recorded timing (replay_plan.hpp), as a fresh session: its own session id, sequence numbers
// from 1, stamps of the moment each sample is sent. It waits for a robot ready to be armed
// (BALANCING) and reports the distance the robot drove next to the recorded one.
// Never against a real robot: neither the hello topic nor RobotState says which backend a
// robot runs, so replay runs only on a loopback participant profile (satyrr_loopback*: this
// host only) and refuses any other (exit 2, saying why). No DDS Security identity of its own
// yet: a robot that requires DDS Security is not reachable by it.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace satyrr::recorder {

struct ReplayOptions {
  std::string bag;
  std::string profiles_file = "/etc/satyrr/dds/satyrr_profiles.xml";
  std::string profile = "satyrr_loopback";
  int domain_id = 0;
  std::uint64_t session_id = 0;  // 0: the first session with commands
  double wait_s = 30.0;          // for a robot ready to arm
  double tail_s = 3.0;           // observing after the last command
  std::string summary_file;
};

void add_replay_options(CLI::App& app, ReplayOptions& o);
// Exit: 0 replayed, 1 bag / DDS / robot error, 2 refused (not a loopback profile).
int replay_main(const ReplayOptions& o);

}  // namespace satyrr::recorder
