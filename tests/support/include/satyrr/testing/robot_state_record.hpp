#pragma once
// One RobotState as a test's observer received it: plain values, no DDS (the DdsObserver fills
// it; verdicts over a run of them are plain functions, testable without a system).
#include <cstdint>

namespace satyrr::testing {

struct RobotStateRecord {
  double t_s = 0.0;  // since the observer started
  std::uint64_t session_id = 0;
  std::uint32_t state = 0;  // RobotState SAFETY_STATE_*
  std::uint32_t reason = 0;
  bool balance_valid = false;
  double pitch_rad = 0.0;
  double velocity_mps = 0.0;
  double position_m = 0.0;
  bool motors_damped = false;
  std::uint64_t controller_session_id = 0;
  std::uint32_t rejected_foreign_commands = 0;
  std::uint32_t device_fault_flags = 0;
  std::uint64_t echo_session_id = 0;
  std::uint32_t echo_seq = 0;
  double yaw_rad = 0.0;
  std::uint32_t loop_overruns = 0;
  std::uint32_t rejected_foreign_writer = 0;
  std::uint32_t rejected_implausible_seq = 0;
  std::uint32_t rejected_operator_control = 0;
  std::uint32_t rejected_link_stats = 0;
};

}  // namespace satyrr::testing
