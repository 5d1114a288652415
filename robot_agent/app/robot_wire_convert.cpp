#include "robot_wire_convert.hpp"

namespace satyrr::robot {
namespace msg = satyrr::wire;

static_assert(static_cast<int>(TeleopMode::kStop) == msg::COMMAND_MODE_STOP);
static_assert(static_cast<int>(TeleopMode::kVelocity) == msg::COMMAND_MODE_VELOCITY);
static_assert(static_cast<int>(TeleopMode::kAcceleration) == msg::COMMAND_MODE_ACCELERATION);

TeleopSetpoint to_setpoint(const msg::TeleopCommand& m) noexcept {
  TeleopSetpoint s;
  const auto mode = static_cast<std::uint32_t>(m.mode());
  s.mode = mode <= static_cast<std::uint32_t>(TeleopMode::kAcceleration)
               ? static_cast<TeleopMode>(mode)
               : TeleopMode::kStop;
  s.forward_velocity_mps = m.forward_velocity_mps();
  s.yaw_rate_radps = m.yaw_rate_radps();
  s.tilt_des_rad = m.tilt_des_rad();
  s.tilt_des_rate_radps = m.tilt_des_rate_radps();
  s.tilt_des_accel_radps2 = m.tilt_des_accel_radps2();
  s.arm_request = m.arm_request();
  return s;
}

CommandSample to_command_sample(const msg::TeleopCommand& m, const WriterId& writer,
                                std::int64_t rx_realtime_ns, std::int64_t rx_mono_ns) noexcept {
  const auto& h = m.header();
  CommandSample s;
  s.session_id = h.session_id();
  s.seq = h.seq();
  s.sample_stamp_realtime_ns = h.sample_stamp_realtime_ns();
  s.send_stamp_realtime_ns = h.send_stamp_realtime_ns();
  s.receive_stamp_realtime_ns = rx_realtime_ns;
  s.receive_mono_ns = rx_mono_ns;
  s.writer = writer;
  s.setpoint = to_setpoint(m);
  return s;
}

OperatorSample to_operator_sample(const msg::OperatorControl& m) noexcept {
  OperatorSample s;
  s.session_id = m.header().session_id();
  s.estop = m.estop();
  s.estop_reset_count = m.estop_reset_count();
  s.session_ended = m.session_ended();
  s.enable_count = m.enable_count();
  return s;
}

OperatorSample to_operator_sample(const msg::OperatorControl& m, const WriterId& writer,
                                  std::int64_t rx_mono_ns) noexcept {
  OperatorSample s = to_operator_sample(m);
  s.writer = writer;
  s.receive_mono_ns = rx_mono_ns;
  return s;
}

bool to_hmi_port_report(const msg::PassivityPort& m, std::int64_t rx_mono_ns,
                        agent::PeerPortReport& r) noexcept {
  if (m.side() != msg::PASSIVITY_PORT_HMI) return false;
  r = agent::to_peer_report(m, rx_mono_ns);
  return true;
}

void fill_robot_state(const RobotStepOutput& out, msg::RobotState& m) noexcept {
  const auto& est = out.control.estimate;
  const auto& so = out.safety;
  m.safety_state(static_cast<std::uint32_t>(so.state));
  m.safety_reason(static_cast<std::uint32_t>(so.reason));
  m.controller_session_id(so.controller_session_id);
  m.motors_damped(so.motor_mode == safety::MotorMode::kDamped);
  m.balance_valid(est.valid);
  m.pitch_rad(est.pitch_rad);
  m.pitch_rate_radps(est.pitch_rate_radps);
  m.position_m(est.x_m);
  m.velocity_mps(est.xd_mps);
  m.yaw_rad(est.yaw_rad);
  m.yaw_rate_radps(est.yaw_rate_radps);
  m.height_m(est.height_m);
  m.velocity_des_mps(out.control.reference.xd_mps);
  m.wheel_torque_nm({out.control.wheel_torque_nm[0], out.control.wheel_torque_nm[1]});
  m.hip_torque_nm({out.control.hip_torque_nm[0], out.control.hip_torque_nm[1]});
}

void fill_robot_limits(const control::ReferenceConfig& reference, msg::RobotState& m) noexcept {
  m.top_speed_mps(reference.top_speed_mps);
  m.max_yaw_rate_radps(reference.max_yaw_rate_radps);
}

void fill_force_feedback(bool valid, double body_force_n, msg::ForceFeedback& m) noexcept {
  m.valid(valid);
  m.force_n({valid ? body_force_n : 0.0, 0.0, 0.0});
  m.torque_nm({0.0, 0.0, 0.0});
}

void fill_robot_port(const agent::PortSample& s, const passivity::PortEnergies& e,
                     msg::PassivityPort& m) noexcept {
  agent::fill_passivity_port(msg::PASSIVITY_PORT_ROBOT, s, e, m);
}

}  // namespace satyrr::robot
