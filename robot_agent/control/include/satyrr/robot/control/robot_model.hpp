#pragma once
// Physical parameters of SATYRR (the `model:` section of robot_model.yaml) and the leg
// geometry derived from them.
//
// Leg geometry (paper §II-A): links 1 and 2 have the same length l; a 1:2 belt makes link 2
// turn relative to link 1 by -2 theta_1, so the wheel moves on a straight line below the hip:
//   hip->knee   = l (sin th1, -cos th1)
//   knee->wheel = l (sin(th1 - 2 th1), -cos(th1 - 2 th1)) = l (-sin th1, -cos th1)
//   h(th1)      = 2 l cos th1          hip-to-wheel-centre distance (vertical, body frame)
//   J_c(th1)    = dh/dth1 = -2 l sin th1
// theta_1 = 0 is the fully extended leg; theta_1 > 0 folds it (h decreases).
// The pendulum length of the WIP is L = h + com_above_hip (wheel centre to body CoM).
// Parsed from YAML by satyrr::robot_control_config (satyrr/robot/control/robot_model_yaml.hpp)
// through the field table below (satyrr/common/config_fields.hpp); the sources of the numbers
// are in deploy/config/robot_model.yaml.
#include <string>

#include "satyrr/common/config_fields.hpp"
#include "satyrr/common/range.hpp"

namespace satyrr::robot::control {

struct RobotModel {
  double gravity_mps2 = 9.81;
  double body_mass_kg = 6.1;              // m_o: everything carried by the wheel axles
  double body_pitch_inertia_kgm2 = 0.12;  // I_o about the body CoM, pitch axis
  double body_yaw_inertia_kgm2 = 0.06;    // about the vertical axis through the axle centre
  double wheel_mass_kg = 0.35;            // one wheel (m_w of eq. 1 is both: 2x this)
  double wheel_inertia_kgm2 = 1.5e-3;     // one wheel about its axle, incl. reflected rotor
  double wheel_radius_m = 0.06;           // r = r_w
  double wheel_separation_m = 0.26;       // r_c, between the wheel contact points
  double leg_link_length_m = 0.14;        // l, both links
  double leg_inertia_kgm2 = 0.01;         // one leg about the hip axis, incl. reflected rotor
  double com_above_hip_m = 0.08;          // body CoM above the hip axis
  double nominal_height_m = 0.22;         // h at the nominal stance (hip 0.28 m above ground)
  double motor_peak_torque_nm = 24.0;     // at the actuator output
  double motor_max_speed_radps = 30.0;    // at the actuator output
  double motor_torque_knee_radps = 20.0;  // full torque up to here, derated to 0 at max speed
  double gear_ratio = 6.0;                // rotor turns per output turn
  // true: the wheel torque reacts on the body (-r u on the pitch equation), as physics says;
  // false: eq. (1) exactly as printed (u is an external force on the axle).
  bool wheel_torque_reacts_on_body = true;

  // Ranges and leg geometry; throws std::invalid_argument naming the field as
  // "<path>.<field>" (path "model" for the `model:` section, "sim.plant" for the plant).
  void validate(const std::string& path = "model") const;
};

template <class V, fields::Of<RobotModel> C>
void visit_fields(V& v, C& c) {
  v.number("gravity_mps2", c.gravity_mps2, Range::closed(9.0, 10.0), "on Earth");
  v.number("body_mass_kg", c.body_mass_kg, Range::positive(),
           "m_o: everything carried by the wheel axles (paper: 6.8 kg in all)");
  v.number("body_pitch_inertia_kgm2", c.body_pitch_inertia_kgm2, Range::positive(),
           "I_o about the body CoM, pitch axis");
  v.number("body_yaw_inertia_kgm2", c.body_yaw_inertia_kgm2, Range::positive(),
           "about the vertical axis through the axle centre");
  v.number("wheel_mass_kg", c.wheel_mass_kg, Range::positive(), "one wheel");
  v.number("wheel_inertia_kgm2", c.wheel_inertia_kgm2, Range::positive(),
           "one wheel about its axle, incl. the reflected rotor");
  v.number("wheel_radius_m", c.wheel_radius_m, Range::positive(), "r = r_w");
  v.number("wheel_separation_m", c.wheel_separation_m, Range::positive(),
           "r_c, between the wheel contact points");
  v.number("leg_link_length_m", c.leg_link_length_m, Range::positive(), "l, both links");
  v.number("leg_inertia_kgm2", c.leg_inertia_kgm2, Range::positive(),
           "one leg about the hip axis, incl. the reflected rotor");
  v.number("com_above_hip_m", c.com_above_hip_m, Range::any(), "body CoM above the hip axis");
  v.number("nominal_height_m", c.nominal_height_m, Range::positive(),
           "h at the nominal stance (paper: hip 0.28 m above ground)");
  v.number("motor_peak_torque_nm", c.motor_peak_torque_nm, Range::positive(),
           "at the actuator output (paper: Mini Cheetah)");
  v.number("motor_max_speed_radps", c.motor_max_speed_radps, Range::positive(),
           "at the actuator output");
  v.number("motor_torque_knee_radps", c.motor_torque_knee_radps, Range::non_negative(),
           "full torque up to here, derated to 0 at max speed");
  v.number("gear_ratio", c.gear_ratio, Range::closed(1.0, 100.0), "rotor turns per output turn");
  v.boolean("wheel_torque_reacts_on_body", c.wheel_torque_reacts_on_body,
            "physics: the wheel torque reacts on the body; false: eq. (1) exactly as printed");
}
// Leg geometry: the nominal height inside the leg's reach, a positive pendulum length.
void check_rules(const RobotModel& m, const fields::RuleCheck& r);

// Leg geometry (see header comment). Angles in rad, lengths in m.
double leg_height_m(const RobotModel& m, double hip_angle_rad);
double leg_jacobian_m_per_rad(const RobotModel& m, double hip_angle_rad);
// Inverse of leg_height_m on theta_1 in [0, pi/2); h is clamped to (0, 2l].
double hip_angle_for_height_rad(const RobotModel& m, double height_m);
// Pendulum length L at hip-to-wheel height h.
inline double pendulum_length_m(const RobotModel& m, double height_m) {
  return height_m + m.com_above_hip_m;
}

}  // namespace satyrr::robot::control
