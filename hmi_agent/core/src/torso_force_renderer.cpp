#include "satyrr/hmi/torso_force_renderer.hpp"

#include <algorithm>
#include <cmath>

namespace satyrr::hmi {

double Ramp::step(bool on, double dt_s) noexcept {
  if (!(dt_s > 0.0)) return value_;
  if (on)
    value_ = rise_s_ > 0.0 ? std::min(1.0, value_ + dt_s / rise_s_) : 1.0;
  else
    value_ = fall_s_ > 0.0 ? std::max(0.0, value_ - dt_s / fall_s_) : 0.0;
  return value_;
}

TorsoForceRenderer::TorsoForceRenderer(const SpringParams& spring, const ActuatorLimits& limits)
    : spring_(spring), limits_(limits), ramp_(limits.ramp_in_s, limits.ramp_out_s) {}

TorsoForces TorsoForceRenderer::step(const Eigen::Vector2d& q, const Eigen::Vector2d& qdot,
                                     const Eigen::Matrix2d& jacobian,
                                     const Eigen::Vector2d& tau_feedback, bool enable,
                                     double dt_s) noexcept {
  TorsoForces out;
  out.ramp = ramp_.step(enable, dt_s);
  const Eigen::Vector2d k(spring_.stiffness_px_npm, spring_.stiffness_gamma_nmprad);
  const Eigen::Vector2d d(spring_.damping_px_nspm, spring_.damping_gamma_nmsprad);
  const Eigen::Vector2d rest(spring_.rest_px_m, spring_.rest_gamma_rad);
  out.spring_tau = -k.cwiseProduct(q - rest) - d.cwiseProduct(qdot);
  const Eigen::Vector2d tau = out.spring_tau + tau_feedback;
  const double det = jacobian.determinant();
  Eigen::Vector2d f = Eigen::Vector2d::Zero();
  if (std::fabs(det) > 1e-9 && tau.allFinite()) {
    f = jacobian.transpose().inverse() * tau;
    last_direction_ = f;
  } else {
    // Kinematics unusable this step: keep the last force (it ramps out, see the pipeline).
    f = last_direction_;
  }
  const double peak = f.cwiseAbs().maxCoeff();
  out.saturation_scale = peak > limits_.max_force_n ? limits_.max_force_n / peak : 1.0;
  f *= out.saturation_scale;
  if (f.allFinite()) last_direction_ = f;
  out.actuator_force_n =
      (out.ramp * f).cwiseMax(-limits_.max_force_n).cwiseMin(limits_.max_force_n);
  return out;
}

}  // namespace satyrr::hmi
