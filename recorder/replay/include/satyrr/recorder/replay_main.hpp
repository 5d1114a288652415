#pragma once
// `satyrr_bag replay BAG`: plays one recorded HMI session's TeleopCommand stream (and its
// OperatorControl samples, which carry the e-stop) into a simulated robot agent at the
// recorded timing (replay_plan.hpp), as a fresh session: its own session id, sequence numbers
// from 1, stamps of the moment each sample is sent. It waits for a robot ready to be armed
// (BALANCING) and reports the distance the robot drove next to the recorded one.
// Never against a real robot: neither the hello topic nor RobotState says which backend a
// robot runs, so replay runs only on a loopback participant profile (satyrr_loopback*: this
// host only) and refuses any other (exit 2, saying why). Under DDS Security it has its own
// identity (--config FILE: a `security:` section as the agents have it, deploy/config/
// replay.yaml; the "replay" role of deploy/security/satyrr-pki: it may publish the HMI's
// topics, so the robot treats it as one more operator session under its authority rules).
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace satyrr::recorder {

struct ReplayOptions {
  std::string bag;
  std::string profiles_file = "/etc/satyrr/dds/satyrr_profiles.xml";
  std::string profile = "satyrr_loopback";
  int domain_id = 0;
  std::uint64_t session_id = 0;  // 0: the first session with commands
  std::string robot;             // the recorded robot to replay; empty: the bag's only one
  double wait_s = 30.0;          // for a robot ready to arm
  double tail_s = 3.0;           // observing after the last command
  std::string summary_file;
  std::string config_file;             // YAML with a security: section; empty: no DDS Security
  std::vector<std::string> overrides;  // --set KEY=VALUE on config_file
};

void add_replay_options(CLI::App& app, ReplayOptions& o);
// Exit: 0 replayed, 1 bag / DDS / robot error, 2 refused (not a loopback profile).
int replay_main(const ReplayOptions& o);

}  // namespace satyrr::recorder
