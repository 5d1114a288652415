#include "satyrr/robot/control/control_config.hpp"

#include <cmath>

#include <string>

#include "satyrr/common/field_check.hpp"

namespace satyrr::robot::control {

ControlConfig default_control_config(const RobotModel& model) {
  ControlConfig c;
  c.model = model;
  c.height.height_des_m = model.nominal_height_m;
  c.limits.wheel_torque_nm = model.motor_peak_torque_nm;
  c.limits.hip_torque_nm = model.motor_peak_torque_nm;
  c.limits.speed_limit_radps = model.motor_max_speed_radps;
  return c;
}

void ControlConfig::validate() const {
  model.validate();
  const FieldCheck f("control");
  f.range("loop_period_s", loop_period_s, Range::closed(1.0 / 10000.0, 1.0 / 50.0));

  const FieldCheck q = f.at("lqr");
  for (std::size_t i = 0; i < lqr.q_diag.size(); ++i) {
    q.range("q_diag[" + std::to_string(i) + "]", lqr.q_diag[i], Range::non_negative());
  }
  q.require(lqr.q_diag[1] > 0.0, "q_diag", "the pitch weight (second entry) must be > 0");
  q.range("r", lqr.r, Range::positive());
  for (std::size_t i = 0; i < lqr.k.size(); ++i) q.range("k[" + std::to_string(i) + "]", lqr.k[i], Range::any());

  const FieldCheck h = f.at("height");
  h.range("height_des_m", height.height_des_m, Range::positive());
  h.require(height.height_des_m < 2.0 * model.leg_link_length_m, "height_des_m",
            "must be below the fully extended leg (2 * model.leg_link_length_m)");
  h.range("kp_nm_per_rad", height.kp_nm_per_rad, Range::non_negative());
  h.range("kd_nm_s_per_rad", height.kd_nm_s_per_rad, Range::non_negative());
  h.range("min_height_m", height.min_height_m, Range::positive());
  h.require(height.min_height_m <= height.height_des_m, "min_height_m", "must not exceed height_des_m");
  h.require(height.min_height_m > 2.0 * model.leg_link_length_m * std::cos(1.35), "min_height_m",
            "must keep the leg off its folded stop (> 2 l cos 1.35 rad)");
  h.range("max_rate_mps", height.max_rate_mps, Range::closed(0.01, 1.0));

  const FieldCheck y = f.at("yaw");
  y.range("kp_nm_per_rad", yaw.kp_nm_per_rad, Range::non_negative());
  y.range("kd_nm_s_per_rad", yaw.kd_nm_s_per_rad, Range::non_negative());
  y.range("max_error_rad", yaw.max_error_rad, Range::positive());

  const FieldCheck r = f.at("reference");
  const ReferenceConfig& rc = reference;
  r.range("top_speed_mps", rc.top_speed_mps, Range::positive());
  // Margin: at top speed the wheel motor must still have torque to balance (the torque-speed
  // knee) and 10 % of its speed for the pitch motion on top of the rolling.
  const double wheel_speed_limit_mps = 0.9 * model.motor_max_speed_radps * model.wheel_radius_m;
  r.require(rc.top_speed_mps <= wheel_speed_limit_mps, "top_speed_mps",
            "must keep a 10 % margin below motor_max_speed x wheel_radius (max " +
                std::to_string(wheel_speed_limit_mps) + " m/s)");
  r.range("accel_limit_mps2", rc.accel_limit_mps2, Range::positive());
  r.range("jerk_limit_mps3", rc.jerk_limit_mps3, Range::positive());
  r.range("lean_smoothing_s", rc.lean_smoothing_s, Range::closed(0.0, 0.2));
  r.range("max_position_error_m", rc.max_position_error_m, Range::positive());
  r.range("stop_max_position_error_m", rc.stop_max_position_error_m, Range::positive());
  r.require(rc.stop_max_position_error_m <= rc.max_position_error_m, "stop_max_position_error_m",
            "must not exceed max_position_error_m");
  r.range("max_yaw_rate_radps", rc.max_yaw_rate_radps, Range::positive());
  r.range("yaw_accel_limit_radps2", rc.yaw_accel_limit_radps2, Range::positive());
  r.range("max_tilt_rad", rc.max_tilt_rad, Range::closed(0.0, 0.35));
  r.range("tilt_rate_limit_radps", rc.tilt_rate_limit_radps, Range::positive());

  const FieldCheck l = f.at("limits");
  l.range("wheel_torque_nm", limits.wheel_torque_nm, Range::positive());
  l.range("hip_torque_nm", limits.hip_torque_nm, Range::positive());
  l.range("speed_limit_radps", limits.speed_limit_radps, Range::positive());
  l.require(limits.wheel_torque_nm <= model.motor_peak_torque_nm, "wheel_torque_nm",
            "exceeds model.motor_peak_torque_nm");
  l.require(limits.hip_torque_nm <= model.motor_peak_torque_nm, "hip_torque_nm", "exceeds model.motor_peak_torque_nm");

  f.at("estimator").range("imu_max_age_s", estimator.imu_max_age_s, Range::positive());

  const FieldCheck fa = f.at("fall");
  fa.range("pitch_limit_rad", fall.pitch_limit_rad, Range::closed(0.05, 1.5));
  fa.range("damping_kd_nm_s_per_rad", fall.damping_kd_nm_s_per_rad, Range::non_negative());

  disturbance.validate(loop_period_s);
}

}  // namespace satyrr::robot::control
