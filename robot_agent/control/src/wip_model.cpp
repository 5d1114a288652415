#include "satyrr/robot/control/wip_model.hpp"

#include <cmath>

namespace satyrr::robot::control {

WipParams wip_params(const RobotModel& m, double height_m) {
  WipParams p;
  p.body_mass_kg = m.body_mass_kg;
  p.body_inertia_kgm2 = m.body_pitch_inertia_kgm2;
  p.wheel_mass_kg = 2.0 * m.wheel_mass_kg;
  p.wheel_inertia_kgm2 = 2.0 * m.wheel_inertia_kgm2;
  p.wheel_radius_m = m.wheel_radius_m;
  p.pendulum_length_m = pendulum_length_m(m, height_m);
  p.gravity_mps2 = m.gravity_mps2;
  p.reaction = m.wheel_torque_reacts_on_body ? 1.0 : 0.0;
  return p;
}

WipParams wip_params(const RobotModel& m) { return wip_params(m, m.nominal_height_m); }

Eigen::Vector2d wip_accelerations(const WipParams& p, const WipState& q, double u_n,
                                  double body_force_n) {
  return wip_accelerations(p, q, u_n, body_force_n, Eigen::Vector2d::Zero());
}

Eigen::Vector2d wip_accelerations(const WipParams& p, const WipState& q, double u_n,
                                  double body_force_n, const Eigen::Vector2d& generalised_force) {
  const double th = q(1);
  const double thd = q(3);
  const double s = std::sin(th);
  const double c = std::cos(th);
  const double ml = p.m_l();
  // M(q) [xdd; thdd] = rhs
  const double m11 = p.m_x();
  const double m12 = ml * c;
  const double m22 = p.j_theta();
  const double rhs1 = u_n + ml * s * thd * thd + body_force_n + generalised_force(0);
  const double rhs2 = ml * p.gravity_mps2 * s - p.reaction * p.wheel_radius_m * u_n +
                      body_force_n * p.pendulum_length_m * c + generalised_force(1);
  const double det = m11 * m22 - m12 * m12;
  return {(m22 * rhs1 - m12 * rhs2) / det, (m11 * rhs2 - m12 * rhs1) / det};
}

WipState wip_derivative(const WipParams& p, const WipState& q, double u_n) {
  const Eigen::Vector2d acc = wip_accelerations(p, q, u_n);
  return {q(2), q(3), acc(0), acc(1)};
}

LinearWip linearise_wip(const WipParams& p) {
  const double ml = p.m_l();
  const double mx = p.m_x();
  const double j = p.j_theta();
  const double g = p.gravity_mps2;
  const double cr = p.reaction * p.wheel_radius_m;
  const double d = mx * j - ml * ml;
  LinearWip lin;
  lin.a.setZero();
  lin.a(0, 2) = 1.0;
  lin.a(1, 3) = 1.0;
  lin.a(2, 1) = -ml * ml * g / d;
  lin.a(3, 1) = mx * ml * g / d;
  lin.b.setZero();
  lin.b(2) = (j + cr * ml) / d;
  lin.b(3) = -(ml + cr * mx) / d;
  return lin;
}

}  // namespace satyrr::robot::control
