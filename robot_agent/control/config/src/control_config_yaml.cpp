#include "satyrr/robot/control/control_config_yaml.hpp"

#include <string>
#include <vector>

namespace satyrr::robot::control {

using config::ConfigSection;
using config::Range;

namespace {

std::array<double, 4> to_array4(const std::vector<double>& v) { return {v[0], v[1], v[2], v[3]}; }
std::vector<double> to_vector(const std::array<double, 4>& a) { return {a.begin(), a.end()}; }

LqrConfig parse_lqr(ConfigSection s) {
  LqrConfig c;
  const std::string src = s.choice("gain_source", "dare", {"dare", "fixed"});
  c.source = src == "dare" ? GainSource::kDare : GainSource::kFixed;
  c.q_diag = to_array4(s.numbers("q_diag", to_vector(c.q_diag), 4, Range::non_negative()));
  c.r = s.number("r", c.r, Range::positive());
  c.k = to_array4(s.numbers("k", to_vector(c.k), 4));
  if (c.q_diag[1] <= 0.0) s.fail("q_diag", "the pitch weight (second entry) must be > 0");
  s.finish();
  return c;
}

}  // namespace

ControlConfig parse_control_config(ConfigSection s, const RobotModel& model) {
  ControlConfig c = default_control_config(model);
  const double rate_hz = s.number("loop_rate_hz", 833.0, Range::closed(50.0, 10000.0));
  c.loop_period_s = 1.0 / rate_hz;
  c.lqr = parse_lqr(s.section("lqr"));

  auto h = s.section("height");
  c.height.height_des_m = h.number("height_des_m", c.height.height_des_m, Range::positive());
  if (c.height.height_des_m >= 2.0 * model.leg_link_length_m) {
    h.fail("height_des_m", "must be below the fully extended leg (2 * model.leg_link_length_m)");
  }
  c.height.kp_nm_per_rad = h.number("kp_nm_per_rad", c.height.kp_nm_per_rad, Range::non_negative());
  c.height.kd_nm_s_per_rad = h.number("kd_nm_s_per_rad", c.height.kd_nm_s_per_rad, Range::non_negative());
  c.height.min_height_m = h.number("min_height_m", c.height.min_height_m, Range::positive());
  c.height.max_rate_mps = h.number("max_rate_mps", c.height.max_rate_mps, Range::closed(0.01, 1.0));
  h.finish();

  auto y = s.section("yaw");
  c.yaw.kp_nm_per_rad = y.number("kp_nm_per_rad", c.yaw.kp_nm_per_rad, Range::non_negative());
  c.yaw.kd_nm_s_per_rad = y.number("kd_nm_s_per_rad", c.yaw.kd_nm_s_per_rad, Range::non_negative());
  c.yaw.max_error_rad = y.number("max_error_rad", c.yaw.max_error_rad, Range::positive());
  y.finish();

  auto r = s.section("reference");
  auto& rc = c.reference;
  rc.top_speed_mps = r.number("top_speed_mps", rc.top_speed_mps, Range::positive());
  // Margin: at top speed the wheel motor must still have torque to balance (the torque-speed
  // knee) and 10 % of its speed for the pitch motion on top of the rolling.
  const double wheel_speed_limit_mps = 0.9 * model.motor_max_speed_radps * model.wheel_radius_m;
  if (rc.top_speed_mps > wheel_speed_limit_mps) {
    r.fail("top_speed_mps", "must keep a 10 % margin below motor_max_speed x wheel_radius (max " +
                                std::to_string(wheel_speed_limit_mps) + " m/s)");
  }
  rc.accel_limit_mps2 = r.number("accel_limit_mps2", rc.accel_limit_mps2, Range::positive());
  rc.jerk_limit_mps3 = r.number("jerk_limit_mps3", rc.jerk_limit_mps3, Range::positive());
  rc.lean_smoothing_s = r.number("lean_smoothing_s", rc.lean_smoothing_s, Range::closed(0.0, 0.2));
  rc.max_position_error_m = r.number("max_position_error_m", rc.max_position_error_m, Range::positive());
  rc.stop_max_position_error_m = r.number("stop_max_position_error_m", rc.stop_max_position_error_m, Range::positive());
  if (rc.stop_max_position_error_m > rc.max_position_error_m) {
    r.fail("stop_max_position_error_m", "must not exceed max_position_error_m");
  }
  rc.max_yaw_rate_radps = r.number("max_yaw_rate_radps", rc.max_yaw_rate_radps, Range::positive());
  rc.yaw_accel_limit_radps2 = r.number("yaw_accel_limit_radps2", rc.yaw_accel_limit_radps2, Range::positive());
  rc.max_tilt_rad = r.number("max_tilt_rad", rc.max_tilt_rad, Range::closed(0.0, 0.35));
  rc.tilt_rate_limit_radps = r.number("tilt_rate_limit_radps", rc.tilt_rate_limit_radps, Range::positive());
  r.finish();

  auto l = s.section("limits");
  c.limits.wheel_torque_nm = l.number("wheel_torque_nm", c.limits.wheel_torque_nm, Range::positive());
  c.limits.hip_torque_nm = l.number("hip_torque_nm", c.limits.hip_torque_nm, Range::positive());
  c.limits.speed_limit_radps = l.number("speed_limit_radps", c.limits.speed_limit_radps, Range::positive());
  if (c.limits.wheel_torque_nm > model.motor_peak_torque_nm) {
    l.fail("wheel_torque_nm", "exceeds model.motor_peak_torque_nm");
  }
  if (c.limits.hip_torque_nm > model.motor_peak_torque_nm) {
    l.fail("hip_torque_nm", "exceeds model.motor_peak_torque_nm");
  }
  l.finish();

  auto e = s.section("estimator");
  c.estimator.imu_max_age_s = e.number("imu_max_age_s", c.estimator.imu_max_age_s, Range::positive());
  c.estimator.extrapolate_pitch = e.boolean("extrapolate_pitch", c.estimator.extrapolate_pitch);
  e.finish();

  auto f = s.section("fall");
  c.fall.pitch_limit_rad = f.number("pitch_limit_rad", c.fall.pitch_limit_rad, Range::closed(0.05, 1.5));
  c.fall.damping_kd_nm_s_per_rad =
      f.number("damping_kd_nm_s_per_rad", c.fall.damping_kd_nm_s_per_rad, Range::non_negative());
  f.finish();

  auto d = s.section("disturbance");
  c.disturbance.enabled = d.boolean("enabled", c.disturbance.enabled);
  c.disturbance.bandwidth_hz = d.number("bandwidth_hz", c.disturbance.bandwidth_hz, Range::closed(0.5, 100.0));
  c.disturbance.output_filter_hz = d.number("output_filter_hz", c.disturbance.output_filter_hz, Range::closed(0.0, 200.0));
  c.disturbance.max_force_n = d.number("max_force_n", c.disturbance.max_force_n, Range::positive());
  if (2.0 * 3.14159265358979323846 * c.disturbance.bandwidth_hz * c.loop_period_s > 0.5) {
    d.fail("bandwidth_hz", "must keep 2 pi bandwidth_hz x loop period <= 0.5 (the discrete observer's margin)");
  }
  d.finish();
  s.finish();
  return config::validated(s, c);
}

}  // namespace satyrr::robot::control
