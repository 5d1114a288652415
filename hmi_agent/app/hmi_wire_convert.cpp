#include "hmi_wire_convert.hpp"

namespace satyrr::hmi {
namespace msg = satyrr::wire;

RobotStateSample to_robot_state_sample(const msg::RobotState& m, std::int64_t rx_mono_ns) {
  const std::uint32_t state = m.safety_state();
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
  s.top_speed_mps = m.top_speed_mps();
  s.max_yaw_rate_radps = m.max_yaw_rate_radps();
  return s;
}

void to_msg(const HmiLoopOutput& o, msg::TeleopCommand& m) {
  const TeleopSetpoint& s = o.setpoint;
  m.mode(static_cast<std::uint32_t>(s.mode));
  m.source(o.scripted ? msg::INPUT_SOURCE_SCRIPTED : static_cast<std::uint32_t>(o.pipeline.source));
  m.forward_velocity_mps(s.forward_velocity_mps);
  m.yaw_rate_radps(s.yaw_rate_radps);
  m.tilt_des_rad(s.tilt_des_rad);
  m.tilt_des_rate_radps(s.tilt_des_rate_radps);
  m.tilt_des_accel_radps2(s.tilt_des_accel_radps2);
  m.arm_request(s.arm_request);
}

void to_msg(const HmiStepOutput& o, msg::HmiState& m) {
  m.force_n({o.wrench.force_n.x(), o.wrench.force_n.y(), o.wrench.force_n.z()});
  m.moment_nm({o.wrench.moment_nm.x(), o.wrench.moment_nm.y(), o.wrench.moment_nm.z()});
  m.cop_valid(o.cop_valid);
  m.cop_x_m(o.cop_x_m);
  m.cop_y_m(o.cop_y_m);
  m.nobody_on_plate(o.nobody_on_plate);
  m.torso_px_m(o.torso_px_m);
  m.torso_gamma_rad(o.torso_gamma_rad);
  m.p_x_input_m(o.p_x_input_m);
  m.theta_h_rad(o.theta_h_rad);
  m.sensitivity_mps_per_rad(o.sensitivity_mps_per_rad);
  m.actuator_force_n({o.actuator_force_n[0], o.actuator_force_n[1]});
  m.spring_ramp(o.spring_ramp);
  m.feedback_ramp(o.feedback_ramp);
}

void to_msg(const HmiLoopOutput& o, bool estop, msg::HmiState& m) {
  to_msg(o.pipeline, m);
  m.stop_reason(static_cast<std::uint32_t>(o.stop_reason));
  m.link_up(o.link_up);
  m.estop(estop);
}

}  // namespace satyrr::hmi
