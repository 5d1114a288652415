#pragma once
// The planar wheeled inverted pendulum (WIP) of the paper's eq. (1).
//
// Sign convention (used everywhere in this code base): x_w positive forward, theta positive
// when the body leans toward +x (forward), u the total wheel force along +x in N
// (u = (tau_L + tau_R) / r). With it, eq. (1) reads
//   (m_o + m_w + I_w/r^2) xdd + m_o L cos(th) thdd - m_o L sin(th) thd^2 = u
//   m_o L cos(th) xdd + (m_o L^2 + I_o) thdd - m_o g L sin(th)          = -c r u
// Eq. (1) as printed has the opposite signs on the coupling terms (the pitch-backward
// convention); with those, the paper's K = [-180, -640, -120, -70] stabilises with neither
// sign, while with the above both K and accEqn (xdd = g th - (m_o L^2 + I_o)/(m_o L) thdd)
// hold. c = 1 when the wheel motors' reaction torque acts on the body (the physical robot),
// c = 0 for eq. (1) exactly as printed. State q = [x_w, th, xd_w, thd].
#include <Eigen/Dense>

#include "satyrr/robot/control/robot_model.hpp"

namespace satyrr::robot::control {

struct WipParams {
  double body_mass_kg = 0.0;        // m_o
  double body_inertia_kgm2 = 0.0;   // I_o about the CoM
  double wheel_mass_kg = 0.0;       // m_w, both wheels
  double wheel_inertia_kgm2 = 0.0;  // I_w, both wheels
  double wheel_radius_m = 0.0;      // r
  double pendulum_length_m = 0.0;   // L
  double gravity_mps2 = 9.81;
  double reaction = 1.0;  // c above: 1 or 0

  double m_x() const {
    return body_mass_kg + wheel_mass_kg + wheel_inertia_kgm2 / (wheel_radius_m * wheel_radius_m);
  }
  double j_theta() const {
    return body_mass_kg * pendulum_length_m * pendulum_length_m + body_inertia_kgm2;
  }
  double m_l() const { return body_mass_kg * pendulum_length_m; }
};

using WipState = Eigen::Vector4d;  // [x_w, th, xd_w, thd]
using WipA = Eigen::Matrix4d;
using WipB = Eigen::Vector4d;

// The WIP at hip-to-wheel height `height_m` (nominal height when omitted).
WipParams wip_params(const RobotModel& m, double height_m);
WipParams wip_params(const RobotModel& m);

// Nonlinear eq. (1): returns [xdd, thdd] for state q, wheel force u and an external
// horizontal force on the body CoM (generalised forces F and F L cos th).
Eigen::Vector2d wip_accelerations(const WipParams& p, const WipState& q, double u_n,
                                  double body_force_n = 0.0);
// The same with generalised forces added to the x and theta equations (N, N m), e.g. a
// ground contact of the body.
Eigen::Vector2d wip_accelerations(const WipParams& p, const WipState& q, double u_n,
                                  double body_force_n, const Eigen::Vector2d& generalised_force);
// qdot = f(q, u).
WipState wip_derivative(const WipParams& p, const WipState& q, double u_n);

// Analytic linearisation about upright (q = 0, u = 0): qdot = A q + B u, where with
// D = m_x J - (m_o L)^2:  xdd = ((J + c r m_o L) u - (m_o L)^2 g th) / D,
//                          thdd = (m_x m_o g L th - (m_o L + c r m_x) u) / D.
struct LinearWip {
  WipA a;
  WipB b;
};
LinearWip linearise_wip(const WipParams& p);

// accEqn (paper eq. 7): desired wheel acceleration from the desired tilt and its second
// derivative, xdd = g th - (m_o L^2 + I_o)/(m_o L) thdd. Exact for the linear model with c = 0.
inline double acc_eqn_mps2(const WipParams& p, double tilt_rad, double tilt_accel_radps2) {
  return p.gravity_mps2 * tilt_rad - p.j_theta() / p.m_l() * tilt_accel_radps2;
}

}  // namespace satyrr::robot::control
