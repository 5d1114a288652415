#include "satyrr/robot/control/balance_gain.hpp"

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
  const LinearWip lin = linearise_wip(wip_params(config.model, config.height.height_des_m));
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
    throw std::runtime_error("balance gain K does not stabilise the controller's model: max |eig| = " +
                             std::to_string(g.spectral_radius) + " (model or K inconsistent)");
  }
  return g;
}

}  // namespace satyrr::robot::control
