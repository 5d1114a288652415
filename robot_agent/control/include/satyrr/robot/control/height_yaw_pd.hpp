#pragma once
// Height and yaw PD (paper §IV-C).
//
// Height, per leg (hip motor, theta_1 as in robot_model.hpp):
//   tau_hip = J_c(th1)^T F_g + Kp (th1_des - th1) + Kd (0 - th1d),
//   J_c = dh/dth1 = -2 l sin th1,  F_g = (m_o / 2) g  (each leg carries half the body),
// so the feedforward -m_o g l sin th1 holds the body (negative: it extends the leg) and
// th1_des = acos(h_des / 2 l).
// Yaw (differential wheel torque, added to the right wheel and taken from the left):
//   tau_yaw = Kp,yaw (gamma_des - gamma) + Kd,yaw (gammad_des - gammad),
//   gamma = r_w / r_c (theta_wR - theta_wL)   (positive = turning left, counter-clockwise
//   seen from above; the yaw moment is tau_yaw * r_c / r_w).
#include "satyrr/robot/control/control_config.hpp"

namespace satyrr::robot::control {

inline double hip_gravity_torque_nm(const RobotModel& m, double hip_angle_rad) {
  return leg_jacobian_m_per_rad(m, hip_angle_rad) * 0.5 * m.body_mass_kg * m.gravity_mps2;
}

inline double height_pd_torque_nm(const RobotModel& m, const HeightConfig& c, double hip_angle_rad,
                                  double hip_rate_radps, double hip_angle_des_rad) {
  return hip_gravity_torque_nm(m, hip_angle_rad) +
         c.kp_nm_per_rad * (hip_angle_des_rad - hip_angle_rad) +
         c.kd_nm_s_per_rad * (0.0 - hip_rate_radps);
}

inline double yaw_pd_torque_nm(const YawConfig& c, double yaw_error_rad,
                               double yaw_rate_error_radps) {
  return c.kp_nm_per_rad * yaw_error_rad + c.kd_nm_s_per_rad * yaw_rate_error_radps;
}

}  // namespace satyrr::robot::control
