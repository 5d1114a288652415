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

void check_rules(const LqrConfig& c, const fields::RuleCheck& r) {
  r.require(c.q_diag[1] > 0.0, "q_diag", "the pitch weight (second entry) must be > 0");
}

void check_rules(const ReferenceConfig& c, const fields::RuleCheck& r) {
  r.require(c.stop_max_position_error_m <= c.max_position_error_m, "stop_max_position_error_m",
            "must not exceed max_position_error_m");
}

void check_rules(const ControlConfig& c, const fields::RuleCheck& r) {
  const RobotModel& model = c.model;
  const HeightConfig& h = c.height;
  r.require(h.height_des_m < 2.0 * model.leg_link_length_m, "height.height_des_m",
            "must be below the fully extended leg (2 * model.leg_link_length_m)");
  r.require(h.min_height_m <= h.height_des_m, "height.min_height_m",
            "must not exceed height_des_m");
  r.require(h.min_height_m > 2.0 * model.leg_link_length_m * std::cos(1.35), "height.min_height_m",
            "must keep the leg off its folded stop (> 2 l cos 1.35 rad)");
  // Margin: at top speed the wheel motor must still have torque to balance (the torque-speed
  // knee) and 10 % of its speed for the pitch motion on top of the rolling.
  const double wheel_speed_limit_mps = 0.9 * model.motor_max_speed_radps * model.wheel_radius_m;
  r.require(c.reference.top_speed_mps <= wheel_speed_limit_mps, "reference.top_speed_mps",
            "must keep a 10 % margin below motor_max_speed x wheel_radius (max " +
                std::to_string(wheel_speed_limit_mps) + " m/s)");
  r.require(c.limits.wheel_torque_nm <= model.motor_peak_torque_nm, "limits.wheel_torque_nm",
            "exceeds model.motor_peak_torque_nm");
  r.require(c.limits.hip_torque_nm <= model.motor_peak_torque_nm, "limits.hip_torque_nm",
            "exceeds model.motor_peak_torque_nm");
  check_bandwidth_rule(c.disturbance, c.loop_period_s, "disturbance.bandwidth_hz", r);
}

void ControlConfig::validate() const {
  model.validate();
  fields::validate_fields(*this, FieldCheck("control"));
}

}  // namespace satyrr::robot::control
