#pragma once
// One network-fault scenario (the table is in scenario_table.cpp) and what a run measured.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "delay_schedule.hpp"

namespace satyrr::fault {

enum class FaultKind { kNone, kLoss, kBlackout, kDelay, kReorder, kDuplicate, kBandwidth };
enum class Direction { kCommand, kState, kBoth };  // command: HMI -> robot; state: robot -> HMI
// What the robot's supervisor must do (thresholds of robot_agent/safety: degrade at 20 %
// loss in the window or window p99 latency > 40 ms held 1.5 s, command stale after 0.1 s).
enum class Expect { kTeleoperated, kDegraded, kSafeStopThenRearm };

struct Scenario {
  std::string name;
  FaultKind kind = FaultKind::kNone;
  Direction direction = Direction::kBoth;
  double loss_percent = 0.0;
  DelayParams delay;            // delay, jitter, reordering, duplication
  double rate_kbit = 0.0;       // bandwidth cap (tbf)
  double tbf_latency_ms = 0.0;  // tbf queue bound
  double start_s = 0.0;         // after both streams flow; 0 with duration < 0: from before start
  double duration_s = -1.0;     // < 0: until the end
  double run_s = 10.0;          // from the moment both streams flow until the HMI is stopped
  Expect expect = Expect::kTeleoperated;
  // Extra command-line arguments of the agents (e.g. "--set" overrides: force feedback tests).
  std::vector<std::string> robot_args, hmi_args;
  bool whole_run() const { return start_s <= 0.0 && duration_s < 0.0; }
  bool affects(Direction d) const { return direction == Direction::kBoth || direction == d; }
};

const std::vector<Scenario>& scenario_table();
std::string describe_fault(const Scenario& s);
std::string describe_expect(Expect e);

struct DelayerCounts {
  bool ran = false;
  std::uint64_t queued = 0, released = 0, held_back = 0, overtaken = 0, duplicated = 0, errors = 0;
  double hold_p50_ms = 0.0, hold_p99_ms = 0.0, hold_mean_ms = 0.0;
};

// One direction: the sender's egress, the receiver's ingress, the injection, the receiving
// agent's monitor.
struct DirectionResult {
  std::uint64_t sent = 0;     // sender's tx_user (originals and copies)
  std::uint64_t copies = 0;   // sender's tx_dup (the delayer's duplicates)
  std::uint64_t arrived = 0;  // receiver's rx_user
  std::uint64_t dropped = 0;  // receiver's rx_user_drop (nftables)
  std::uint64_t meta_sent = 0, meta_arrived = 0, meta_dropped = 0;
  std::uint64_t tbf_sent = 0, tbf_dropped = 0;  // tc -s on the sender's veth
  std::uint64_t netem_sent = 0, netem_dropped = 0;
  DelayerCounts delayer;
  double wire_loss_percent = 0.0;
  // Receiving monitor (summary link:).
  double received = 0.0, lost = 0.0, loss_percent = 0.0, reordered = 0.0, duplicates = 0.0;
  double one_way_p50_ms = 0.0, one_way_p99_ms = 0.0;
  bool one_way_valid = false;
};

struct ScenarioResult {
  std::string mechanism;  // what injected the fault
  int robot_status = -1, hmi_status = -1;
  std::string robot_stderr, hmi_stderr;
  DirectionResult command, state;
  double rtt_p50_ms = 0.0;
  bool rtt_valid = false;
  // Times in the robot agent's clock (seconds since it started). Switching a fault takes
  // one tc/nft/iptables run per namespace (tens of ms, more on a busy machine): *_t_s is
  // taken before the first one (the fault cannot act earlier), *_done_t_s after the last
  // (it acts by then).
  double fault_on_t_s = -1.0, fault_on_done_t_s = -1.0, fault_off_t_s = -1.0,
         fault_off_done_t_s = -1.0;
  double arm_t_s = -1.0, rearm_t_s = -1.0;
  double hmi_stop_t_s = -1.0;       // when the harness stopped the HMI (its session ends then)
  double robot_start_unix_s = 0.0;  // wall clock at robot_t() == 0, to align the robot's own times
  YAML::Node robot_summary, hmi_summary;
  std::vector<std::string> notes;
};

}  // namespace satyrr::fault
