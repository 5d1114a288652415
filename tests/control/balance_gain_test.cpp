#include "satyrr/robot/control/balance_gain.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "satyrr/robot/control/wip_model.hpp"

namespace sc = satyrr::robot::control;

namespace {

sc::ControlConfig paper_k_config(bool reaction) {
  sc::RobotModel m;
  m.wheel_torque_reacts_on_body = reaction;
  sc::ControlConfig c = sc::default_control_config(m);
  c.lqr.source = sc::GainSource::kFixed;
  return c;
}

// The printed eq. (1) is our model with theta -> -theta: A' = T A T, B' = T B.
sc::DiscreteSystem flipped_pitch(const sc::DiscreteSystem& s) {
  Eigen::Matrix4d t = Eigen::Vector4d(1, -1, 1, -1).asDiagonal();
  return {t * s.a * t, t * s.b};
}

}  // namespace

TEST(BalanceGain, paper_k_stabilises_nominal_discrete_model_at_loop_period) {
  for (const bool reaction : {true, false}) {
    const sc::BalanceGain g = sc::design_balance_gain(paper_k_config(reaction));
    EXPECT_LT(g.spectral_radius, 1.0) << "paper K, reaction torque " << reaction;
    EXPECT_GT(g.spectral_radius, 0.99) << "slow pendulum modes expected close to 1";
  }
  // And at the paper's own 1 ms.
  sc::ControlConfig c = paper_k_config(false);
  c.loop_period_s = 1e-3;
  EXPECT_LT(sc::design_balance_gain(c).spectral_radius, 1.0);
}

TEST(BalanceGain, paper_k_and_pitch_convention_agree_only_forward_positive) {
  const sc::BalanceGain g = sc::design_balance_gain(paper_k_config(false));
  const sc::DiscreteSystem printed = flipped_pitch(g.plant);
  EXPECT_GT(sc::closed_loop_spectral_radius(printed, g.k), 1.0)
      << "with eq. (1)'s printed coupling signs the paper's K must not stabilise";
  EXPECT_GT(sc::closed_loop_spectral_radius(printed, -g.k), 1.0)
      << "nor its negative: only the theta-forward-positive convention fits K";
}

TEST(BalanceGain, default_lqr_has_paper_k_signs_and_reports_dare_residual) {
  const sc::ControlConfig c = sc::default_control_config(sc::RobotModel{});
  const sc::BalanceGain g = sc::design_balance_gain(c);
  EXPECT_LT(g.dare_residual, 1e-9);
  EXPECT_GT(g.dare_iterations, 0);
  EXPECT_LT(g.spectral_radius, 1.0);
  for (int i = 0; i < 4; ++i)
    EXPECT_LT(g.k(i), 0.0) << "K(" << i << ") sign as the paper's K: " << g.k;
  RecordProperty("K", ::testing::PrintToString(g.k));
  std::printf(
      "default K = [%.1f, %.1f, %.1f, %.1f], DARE residual %.2e after %d doublings, max|eig| "
      "%.6f\n",
      g.k(0), g.k(1), g.k(2), g.k(3), g.dare_residual, g.dare_iterations, g.spectral_radius);
}

TEST(BalanceGain, destabilising_fixed_k_is_rejected_at_setup) {
  sc::ControlConfig c = paper_k_config(true);
  c.lqr.k = {180.0, 640.0, 120.0, 70.0};
  EXPECT_THROW(sc::design_balance_gain(c), std::runtime_error);
}
