#include "satyrr/robot/control/robot_model.hpp"

#include <algorithm>
#include <cmath>

#include "satyrr/common/field_check.hpp"

namespace satyrr::robot::control {

void RobotModel::validate(const std::string& path) const {
  const FieldCheck f(path);
  f.range("gravity_mps2", gravity_mps2, Range::closed(9.0, 10.0));
  f.range("body_mass_kg", body_mass_kg, Range::positive());
  f.range("body_pitch_inertia_kgm2", body_pitch_inertia_kgm2, Range::positive());
  f.range("body_yaw_inertia_kgm2", body_yaw_inertia_kgm2, Range::positive());
  f.range("wheel_mass_kg", wheel_mass_kg, Range::positive());
  f.range("wheel_inertia_kgm2", wheel_inertia_kgm2, Range::positive());
  f.range("wheel_radius_m", wheel_radius_m, Range::positive());
  f.range("wheel_separation_m", wheel_separation_m, Range::positive());
  f.range("leg_link_length_m", leg_link_length_m, Range::positive());
  f.range("leg_inertia_kgm2", leg_inertia_kgm2, Range::positive());
  f.range("com_above_hip_m", com_above_hip_m, Range::any());
  f.range("nominal_height_m", nominal_height_m, Range::positive());
  f.range("motor_peak_torque_nm", motor_peak_torque_nm, Range::positive());
  f.range("motor_max_speed_radps", motor_max_speed_radps, Range::positive());
  f.range("motor_torque_knee_radps", motor_torque_knee_radps, Range::non_negative());
  f.range("gear_ratio", gear_ratio, Range::closed(1.0, 100.0));
  f.require(nominal_height_m < 2.0 * leg_link_length_m, "nominal_height_m",
            "must be below the fully extended leg 2 * leg_link_length_m = " +
                std::to_string(2.0 * leg_link_length_m) + " m");
  f.require(motor_torque_knee_radps < motor_max_speed_radps, "motor_torque_knee_radps",
            "must be below motor_max_speed_radps");
  f.require(pendulum_length_m(*this, nominal_height_m) > 0.0, "com_above_hip_m",
            "gives a non-positive pendulum length at the nominal height");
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
