#pragma once
// The balance gain K (u = -K (q - q_ref), u the wheel force in N) for the controller's
// model: linearise eq. (1) about upright at the desired height, discretise with ZOH at the
// loop period, then either solve the DARE for Q, R from config or take the fixed K.
// Either way the nominal closed loop Ad - Bd K must have all eigenvalues inside the unit
// circle, otherwise construction throws (setup only).
#include <Eigen/Dense>

#include "satyrr/robot/control/control_config.hpp"
#include "satyrr/robot/control/discretise.hpp"

namespace satyrr::robot::control {

struct BalanceGain {
  Eigen::RowVector4d k = Eigen::RowVector4d::Zero();
  GainSource source = GainSource::kDare;
  DiscreteSystem plant;                 // nominal (Ad, Bd)
  double dare_residual = 0.0;           // 0 for a fixed K
  int dare_iterations = 0;
  double spectral_radius = 0.0;         // max |eig(Ad - Bd K)|
};

// Throws std::runtime_error when the DARE fails or the closed loop is not stable.
BalanceGain design_balance_gain(const ControlConfig& config);

// max |eig(a - b k)|.
double closed_loop_spectral_radius(const DiscreteSystem& sys, const Eigen::RowVector4d& k);

}  // namespace satyrr::robot::control
