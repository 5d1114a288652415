#pragma once
// The balance gain K (u = -K (q - q_ref), u the wheel force in N) for the controller's
// model: linearise eq. (1) about upright at the desired height, discretise with ZOH at the
// loop period, then either solve the DARE for Q, R from config or take the fixed K.
// Either way the nominal closed loop Ad - Bd K must have all eigenvalues inside the unit
// circle, otherwise construction throws (setup only).
#include <Eigen/Dense>
#include <array>

#include "satyrr/robot/control/control_config.hpp"
#include "satyrr/robot/control/discretise.hpp"

namespace satyrr::robot::control {

struct BalanceGain {
  Eigen::RowVector4d k = Eigen::RowVector4d::Zero();
  GainSource source = GainSource::kDare;
  DiscreteSystem plant;        // nominal (Ad, Bd)
  double dare_residual = 0.0;  // 0 for a fixed K
  int dare_iterations = 0;
  double spectral_radius = 0.0;  // max |eig(Ad - Bd K)|
};

// Throws std::runtime_error when the DARE fails or the closed loop is not stable.
BalanceGain design_balance_gain(const ControlConfig& config);
// The same at hip-to-wheel height `height_m` (the WIP linearised there).
BalanceGain design_balance_gain(const ControlConfig& config, double height_m);

// The balance gain scheduled over the height (the e-stop lowers the body before it damps):
// K designed (DARE for Q, R, or the fixed K) at kPoints heights evenly spaced over
// [height.min_height_m, height.height_des_m], linearly interpolated in between. Checked
// stable at every design height and at every midpoint with the interpolated K (the
// midpoint's own model); construction throws std::runtime_error otherwise (setup only).
struct BalanceGainSchedule {
  static constexpr int kPoints = 8;
  std::array<double, kPoints> height_m{};
  std::array<Eigen::RowVector4d, kPoints> k{};
  int points = 1;                    // 1 when min_height_m == height_des_m
  double max_spectral_radius = 0.0;  // over design heights and midpoints

  // Interpolated K at `height_m` (clamped to the range). Allocation-free.
  Eigen::RowVector4d at(double height_m) const noexcept;
};
BalanceGainSchedule design_balance_gain_schedule(const ControlConfig& config);

// max |eig(a - b k)|.
double closed_loop_spectral_radius(const DiscreteSystem& sys, const Eigen::RowVector4d& k);

}  // namespace satyrr::robot::control
