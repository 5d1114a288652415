#pragma once
// Actuator force commands: the virtual spring plus the force-feedback wrench, through J^T.
//
//   tau_spring = -K (q - q_rest) - D qdot            q = (p_x, gamma_h), K, D diagonal >= 0
//   tau        = tau_spring + r_ff * tau_ff          (tau_ff from the ForceFeedback hook)
//   f_raw      = J^-T tau                            actuator forces, N (J = dl/dq)
//   f          = r * s * f_raw,  s = min(1, F_max / max_i |f_raw_i|)
// The saturation scales both forces by the same factor, so the rendered generalised force
// keeps its direction; |f_i| <= F_max always holds. r in [0, 1] is the enable ramp: it rises
// at 1/ramp_in_s while enabled and healthy, and falls at 1/ramp_out_s on disable or on an
// HMI device fault, so the operator leaning on the spring is never dropped in one step.
// r_ff is the force-feedback ramp (same idea, its own times; see ForceFeedbackGate).
#include <Eigen/Dense>

#include "satyrr/hmi/pilot_profile.hpp"

namespace satyrr::hmi {

struct ActuatorLimits {
  double max_force_n = 100.0;
  double ramp_in_s = 1.0;
  double ramp_out_s = 0.5;
};

// A ramp factor in [0, 1] moving toward 0 or 1 at a bounded rate.
class Ramp {
 public:
  Ramp(double rise_s, double fall_s) : rise_s_(rise_s), fall_s_(fall_s) {}
  double step(bool on, double dt_s) noexcept;
  double value() const noexcept { return value_; }

 private:
  double rise_s_, fall_s_;
  double value_ = 0.0;
};

struct TorsoForces {
  Eigen::Vector2d actuator_force_n = Eigen::Vector2d::Zero();  // left, right
  Eigen::Vector2d spring_tau = Eigen::Vector2d::Zero();        // (N, N m) before saturation
  double saturation_scale = 1.0;
  double ramp = 0.0;
};

class TorsoForceRenderer {
 public:
  TorsoForceRenderer(const SpringParams& spring, const ActuatorLimits& limits);
  // `enable` false (disabled, or an HMI device fault) ramps the forces out.
  TorsoForces step(const Eigen::Vector2d& q, const Eigen::Vector2d& qdot,
                   const Eigen::Matrix2d& jacobian, const Eigen::Vector2d& tau_feedback,
                   bool enable, double dt_s) noexcept;
  double ramp() const noexcept { return ramp_.value(); }
  const ActuatorLimits& limits() const noexcept { return limits_; }

 private:
  SpringParams spring_;
  ActuatorLimits limits_;
  Ramp ramp_;
  Eigen::Vector2d last_direction_ = Eigen::Vector2d::Zero();
};

}  // namespace satyrr::hmi
