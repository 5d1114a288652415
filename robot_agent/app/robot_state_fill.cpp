#include "robot_state_fill.hpp"

namespace satyrr::robot {
namespace msg = satyrr::wire;

void fill_robot_state(const RobotStepOutput& out, msg::RobotState& m) noexcept {
  const auto& est = out.control.estimate;
  const auto& so = out.safety;
  m.safety_state(static_cast<msg::SafetyState>(so.state));
  m.safety_reason(static_cast<std::uint32_t>(so.reason));
  m.controller_session_id(so.controller_session_id);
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

}  // namespace satyrr::robot
