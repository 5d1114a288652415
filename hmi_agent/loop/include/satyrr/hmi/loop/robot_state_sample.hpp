#pragma once
// The HMI's plain copy of the newest RobotState, handed from the DDS listener to the loop
// through a LatestSlot; the DDS edge classifies the safety state for the operator loop.
#include <cstdint>

namespace satyrr::hmi {

struct RobotStateSample {
  std::uint64_t session_id = 0;
  std::uint32_t seq = 0;
  std::int64_t receive_mono_ns = 0;
  std::uint32_t safety_state = 0;   // RobotState SAFETY_STATE_*
  std::uint32_t safety_reason = 0;  // RobotState SAFETY_REASON_*
  bool driven = false;              // TELEOPERATED or DEGRADED: the operator's commands drive it
  bool waits_for_arm = false;       // BALANCING or SAFE_STOP: an arm press would arm it
  bool balance_valid = false;
  double pitch_rad = 0.0;
  double velocity_mps = 0.0;
  double position_m = 0.0;
  std::uint64_t controller_session_id = 0;
  bool motors_damped = true;
  std::uint32_t device_fault_flags = 0;  // RobotState.msg's layout (msg_names decodes it)
  // The robot's limits (RobotState.top_speed_mps, .max_yaw_rate_radps; wire v2): the HMI
  // never commands beyond them. 0: not announced (nothing capped).
  double top_speed_mps = 0.0;
  double max_yaw_rate_radps = 0.0;
};

}  // namespace satyrr::hmi
