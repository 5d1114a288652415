#include "satyrr/robot/control/robot_model.hpp"

#include <algorithm>
#include <cmath>

#include "satyrr/common/field_check.hpp"

namespace satyrr::robot::control {

void check_rules(const RobotModel& m, const fields::RuleCheck& r) {
  r.require(m.nominal_height_m < 2.0 * m.leg_link_length_m, "nominal_height_m",
            "must be below the fully extended leg 2 * leg_link_length_m = " +
                std::to_string(2.0 * m.leg_link_length_m) + " m");
  r.require(m.motor_torque_knee_radps < m.motor_max_speed_radps, "motor_torque_knee_radps",
            "must be below motor_max_speed_radps");
  r.require(pendulum_length_m(m, m.nominal_height_m) > 0.0, "com_above_hip_m",
            "gives a non-positive pendulum length at the nominal height");
}

void RobotModel::validate(const std::string& path) const {
  fields::validate_fields(*this, FieldCheck(path));
}

double leg_height_m(const RobotModel& m, double hip_angle_rad) {
  return 2.0 * m.leg_link_length_m * std::cos(hip_angle_rad);
}

double leg_jacobian_m_per_rad(const RobotModel& m, double hip_angle_rad) {
  return -2.0 * m.leg_link_length_m * std::sin(hip_angle_rad);
}

double hip_angle_for_height_rad(const RobotModel& m, double height_m) {
  const double ratio = std::clamp(height_m / (2.0 * m.leg_link_length_m), 1e-6, 1.0);
  return std::acos(ratio);
}

}  // namespace satyrr::robot::control
