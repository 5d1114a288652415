#include "satyrr/robot/control/balance_gain.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "satyrr/robot/control/dare.hpp"
#include "satyrr/robot/control/wip_model.hpp"

namespace satyrr::robot::control {

double closed_loop_spectral_radius(const DiscreteSystem& sys, const Eigen::RowVector4d& k) {
  const Eigen::MatrixXd cl = sys.a - sys.b * k;
  return cl.eigenvalues().cwiseAbs().maxCoeff();
}

BalanceGain design_balance_gain(const ControlConfig& config) {
  return design_balance_gain(config, config.height.height_des_m);
}

BalanceGain design_balance_gain(const ControlConfig& config, double height_m) {
  const LinearWip lin = linearise_wip(wip_params(config.model, height_m));
  BalanceGain g;
  g.plant = zoh_discretise(lin.a, lin.b, config.loop_period_s);
  g.source = config.lqr.source;
  if (config.lqr.source == GainSource::kDare) {
    Eigen::Matrix4d q = Eigen::Matrix4d::Zero();
    for (int i = 0; i < 4; ++i) q(i, i) = config.lqr.q_diag[static_cast<std::size_t>(i)];
    const Eigen::MatrixXd r = Eigen::MatrixXd::Constant(1, 1, config.lqr.r);
    const DareResult res = solve_dare_or_throw(g.plant.a, g.plant.b, q, r);
    g.k = res.k;
    g.dare_residual = res.residual;
    g.dare_iterations = res.iterations;
  } else {
    g.k << config.lqr.k[0], config.lqr.k[1], config.lqr.k[2], config.lqr.k[3];
  }
  g.spectral_radius = closed_loop_spectral_radius(g.plant, g.k);
  if (!(g.spectral_radius < 1.0)) {
    throw std::runtime_error("balance gain K does not stabilise the controller's model at height " +
                             std::to_string(height_m) + " m: max |eig| = " +
                             std::to_string(g.spectral_radius) + " (model or K inconsistent)");
  }
  return g;
}

Eigen::RowVector4d BalanceGainSchedule::at(double h) const noexcept {
  if (points <= 1 || !(h > height_m[0])) return k[0];
  const auto last = static_cast<std::size_t>(points - 1);
  if (h >= height_m[last]) return k[last];
  const double step = (height_m[last] - height_m[0]) / static_cast<double>(last);
  const auto i = std::min(last - 1, static_cast<std::size_t>((h - height_m[0]) / step));
  const double w = (h - height_m[i]) / step;
  return (1.0 - w) * k[i] + w * k[i + 1];
}

BalanceGainSchedule design_balance_gain_schedule(const ControlConfig& config) {
  BalanceGainSchedule s;
  const double lo = config.height.min_height_m, hi = config.height.height_des_m;
  s.points = hi - lo > 1e-6 ? BalanceGainSchedule::kPoints : 1;
  for (int i = 0; i < s.points; ++i) {
    const auto n = static_cast<std::size_t>(i);
    s.height_m[n] = s.points == 1 ? hi : lo + (hi - lo) * i / (s.points - 1);
    const BalanceGain g = design_balance_gain(config, s.height_m[n]);  // throws when unstable
    s.k[n] = g.k;
    s.max_spectral_radius = std::max(s.max_spectral_radius, g.spectral_radius);
  }
  for (int i = 0; i + 1 < s.points; ++i) {
    const double mid = 0.5 * (s.height_m[static_cast<std::size_t>(i)] +
                              s.height_m[static_cast<std::size_t>(i) + 1]);
    const LinearWip lin = linearise_wip(wip_params(config.model, mid));
    const double rho =
        closed_loop_spectral_radius(zoh_discretise(lin.a, lin.b, config.loop_period_s), s.at(mid));
    s.max_spectral_radius = std::max(s.max_spectral_radius, rho);
    if (!(rho < 1.0)) {
      throw std::runtime_error("scheduled balance gain does not stabilise the model at height " +
                               std::to_string(mid) + " m: max |eig| = " + std::to_string(rho));
    }
  }
  return s;
}

}  // namespace satyrr::robot::control
