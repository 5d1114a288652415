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
// Parsed from YAML by satyrr::robot_control_config (satyrr/robot/control/robot_model_yaml.hpp).
#include <string>

namespace satyrr::robot::control {

struct RobotModel {
  double gravity_mps2 = 9.81;
  double body_mass_kg = 6.1;               // m_o: everything carried by the wheel axles
  double body_pitch_inertia_kgm2 = 0.12;   // I_o about the body CoM, pitch axis
  double body_yaw_inertia_kgm2 = 0.06;     // about the vertical axis through the axle centre
  double wheel_mass_kg = 0.35;             // one wheel (m_w of eq. 1 is both: 2x this)
  double wheel_inertia_kgm2 = 1.5e-3;      // one wheel about its axle, incl. reflected rotor
  double wheel_radius_m = 0.06;            // r = r_w
  double wheel_separation_m = 0.26;        // r_c, between the wheel contact points
  double leg_link_length_m = 0.14;         // l, both links
  double leg_inertia_kgm2 = 0.01;          // one leg about the hip axis, incl. reflected rotor
  double com_above_hip_m = 0.08;           // body CoM above the hip axis
  double nominal_height_m = 0.22;          // h at the nominal stance (hip 0.28 m above ground)
  double motor_peak_torque_nm = 24.0;      // at the actuator output
  double motor_max_speed_radps = 30.0;     // at the actuator output
  double motor_torque_knee_radps = 20.0;   // full torque up to here, derated to 0 at max speed
  double gear_ratio = 6.0;                 // rotor turns per output turn
  // true: the wheel torque reacts on the body (-r u on the pitch equation), as physics says;
  // false: eq. (1) exactly as printed (u is an external force on the axle).
  bool wheel_torque_reacts_on_body = true;

  // Ranges and leg geometry; throws std::invalid_argument naming the field as
  // "<path>.<field>" (path "model" for the `model:` section, "sim.plant" for the plant).
  void validate(const std::string& path = "model") const;
};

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
