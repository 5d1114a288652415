#include "trace_row.hpp"

namespace satyrr::experiment {

TraceRow trace_row(double run_t_s, const ChainSample& s, const robot::sim::PlantState& truth,
                   double odo_x_m, double odo_y_m) noexcept {
  const auto& est = s.robot.control.estimate;
  const auto& ref = s.robot.control.reference;
  TraceRow r;
  r.t_s = run_t_s;
  r.x_m = truth.pos_x_m;
  r.y_m = truth.pos_y_m;
  r.yaw_rad = truth.yaw_rad;
  r.pitch_rad = truth.pitch_rad;
  r.speed_mps = truth.xd_mps;
  r.odo_x_m = odo_x_m;
  r.odo_y_m = odo_y_m;
  r.est_x_m = est.x_m;
  r.est_speed_mps = est.xd_mps;
  r.est_pitch_rad = est.pitch_rad;
  r.des_x_m = ref.x_m;
  r.des_speed_mps = ref.xd_mps;
  r.des_tilt_rad = ref.tilt_rad;
  r.des_yaw_rate_radps = ref.yaw_rate_radps;
  r.wheel_torque_l_nm = s.robot.control.wheel_torque_nm[0];
  r.wheel_torque_r_nm = s.robot.control.wheel_torque_nm[1];
  r.hip_torque_l_nm = s.robot.control.hip_torque_nm[0];
  r.hip_torque_r_nm = s.robot.control.hip_torque_nm[1];
  r.pilot_cop_x_m = s.hmi.cop_x_m;
  r.pilot_lean_m = s.hmi.torso_px_m;
  r.pilot_twist_rad = s.hmi.torso_gamma_rad;
  r.theta_h_rad = s.hmi.theta_h_rad;
  r.cmd_speed_mps = s.command.forward_velocity_mps;
  r.cmd_yaw_rate_radps = s.command.yaw_rate_radps;
  r.cmd_tilt_rad = s.command.tilt_des_rad;
  r.wish_speed_mps = s.wish.speed_mps;
  r.wish_yaw_rate_radps = s.wish.yaw_rate_radps;
  r.safety_state = static_cast<int>(s.robot.safety.state);
  return r;
}

}  // namespace satyrr::experiment
