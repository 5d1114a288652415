#include "robot_state_sample.hpp"

namespace satyrr::hmi {
namespace msg = satyrr::wire;

RobotStateSample to_robot_state_sample(const msg::RobotState& m, std::int64_t rx_mono_ns) {
  const msg::SafetyState state = m.safety_state();
  RobotStateSample s;
  s.session_id = m.header().session_id();
  s.seq = m.header().seq();
  s.receive_mono_ns = rx_mono_ns;
  s.safety_state = static_cast<std::uint32_t>(state);
  s.safety_reason = m.safety_reason();
  s.driven = state == msg::SAFETY_STATE_TELEOPERATED || state == msg::SAFETY_STATE_DEGRADED;
  s.waits_for_arm = state == msg::SAFETY_STATE_BALANCING || state == msg::SAFETY_STATE_SAFE_STOP;
  s.balance_valid = m.balance_valid();
  s.pitch_rad = m.pitch_rad();
  s.velocity_mps = m.velocity_mps();
  s.position_m = m.position_m();
  s.controller_session_id = m.controller_session_id();
  s.motors_damped = m.motors_damped();
  s.device_fault_flags = m.device_fault_flags();
  return s;
}

}  // namespace satyrr::hmi
