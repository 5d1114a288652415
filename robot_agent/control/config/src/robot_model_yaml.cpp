#include "satyrr/robot/control/robot_model_yaml.hpp"

namespace satyrr::robot::control {

using config::Range;

RobotModel parse_robot_model(config::ConfigSection s) {
  RobotModel m;
  const RobotModel d;
  m.gravity_mps2 = s.number("gravity_mps2", d.gravity_mps2, Range::closed(9.0, 10.0));
  m.body_mass_kg = s.number("body_mass_kg", d.body_mass_kg, Range::positive());
  m.body_pitch_inertia_kgm2 = s.number("body_pitch_inertia_kgm2", d.body_pitch_inertia_kgm2, Range::positive());
  m.body_yaw_inertia_kgm2 = s.number("body_yaw_inertia_kgm2", d.body_yaw_inertia_kgm2, Range::positive());
  m.wheel_mass_kg = s.number("wheel_mass_kg", d.wheel_mass_kg, Range::positive());
  m.wheel_inertia_kgm2 = s.number("wheel_inertia_kgm2", d.wheel_inertia_kgm2, Range::positive());
  m.wheel_radius_m = s.number("wheel_radius_m", d.wheel_radius_m, Range::positive());
  m.wheel_separation_m = s.number("wheel_separation_m", d.wheel_separation_m, Range::positive());
  m.leg_link_length_m = s.number("leg_link_length_m", d.leg_link_length_m, Range::positive());
  m.leg_inertia_kgm2 = s.number("leg_inertia_kgm2", d.leg_inertia_kgm2, Range::positive());
  m.com_above_hip_m = s.number("com_above_hip_m", d.com_above_hip_m, Range::any());
  m.nominal_height_m = s.number("nominal_height_m", d.nominal_height_m, Range::positive());
  m.motor_peak_torque_nm = s.number("motor_peak_torque_nm", d.motor_peak_torque_nm, Range::positive());
  m.motor_max_speed_radps = s.number("motor_max_speed_radps", d.motor_max_speed_radps, Range::positive());
  m.motor_torque_knee_radps = s.number("motor_torque_knee_radps", d.motor_torque_knee_radps, Range::non_negative());
  m.gear_ratio = s.number("gear_ratio", d.gear_ratio, Range::closed(1.0, 100.0));
  m.wheel_torque_reacts_on_body = s.boolean("wheel_torque_reacts_on_body", d.wheel_torque_reacts_on_body);
  if (m.nominal_height_m >= 2.0 * m.leg_link_length_m) {
    s.fail("nominal_height_m", "must be below the fully extended leg 2 * leg_link_length_m = " +
                                   std::to_string(2.0 * m.leg_link_length_m) + " m");
  }
  if (m.motor_torque_knee_radps >= m.motor_max_speed_radps) {
    s.fail("motor_torque_knee_radps", "must be below motor_max_speed_radps");
  }
  if (pendulum_length_m(m, m.nominal_height_m) <= 0.0) {
    s.fail("com_above_hip_m", "gives a non-positive pendulum length at the nominal height");
  }
  s.finish();
  return config::validated(s, m);
}

}  // namespace satyrr::robot::control
