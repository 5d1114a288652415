// The generalised-momentum disturbance observer alone (label unit): driven by the nonlinear
// WIP of wip_model.hpp integrated finely here, balanced by the paper's K, so the inputs are
// exact and every error is the observer's.
#include "satyrr/robot/control/disturbance_observer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "satyrr/common/config_reader.hpp"
#include "satyrr/robot/control/control_config.hpp"
#include "satyrr/robot/control/control_config_yaml.hpp"
#include "satyrr/robot/control/wip_model.hpp"

namespace sc = satyrr::robot::control;

namespace {

constexpr double kDt = 0.001;

// The observer's own first-order lag (no output filter), so its time constant is checked.
sc::DisturbanceObserverConfig unfiltered() {
  sc::DisturbanceObserverConfig c;
  c.output_filter_hz = 0.0;
  return c;
}

// The WIP with the paper's K about x_ref (u = -K (q - q_ref) + u_ff), a push F on the body and
// an extra wheel torque d the observer is not told about; the observer sees the exact state
// and the wheel torque the controller commanded.
struct Bench {
  sc::RobotModel model;
  sc::WipParams p = sc::wip_params(model);
  sc::DisturbanceObserver obs{model, unfiltered(), kDt};
  sc::WipState q = sc::WipState::Zero();
  double x_ref = 0.0, xd_ref = 0.0, xdd_ref = 0.0;
  std::uint64_t samples = 0;

  const sc::DisturbanceEstimate& step(double push_n, double hidden_wheel_torque_nm = 0.0) {
    const Eigen::Vector4d k(-180.0, -640.0, -120.0, -70.0);
    const Eigen::Vector4d err(q(0) - x_ref, q(1), q(2) - xd_ref, q(3));
    const double u = p.m_x() * xdd_ref - k.dot(err);
    const double u_true = u + hidden_wheel_torque_nm / p.wheel_radius_m;
    for (int i = 0; i < 10; ++i) {  // 0.1 ms Euler substeps
      const Eigen::Vector2d a = sc::wip_accelerations(p, q, u_true, push_n);
      q(0) += q(2) * kDt / 10;
      q(1) += q(3) * kDt / 10;
      q(2) += a(0) * kDt / 10;
      q(3) += a(1) * kDt / 10;
    }
    xd_ref += xdd_ref * kDt;
    x_ref += xd_ref * kDt;
    sc::DisturbanceInput in;
    in.valid = true;
    in.pitch_rad = q(1);
    in.pitch_rate_radps = q(3);
    in.xd_mps = q(2);
    in.height_m = model.nominal_height_m;
    in.wheel_torque_sum_nm = u * p.wheel_radius_m;
    in.rate_sample_count = ++samples;
    return obs.update(in, kDt);
  }
};

}  // namespace

TEST(DisturbanceObserver, at_rest_the_estimate_is_zero) {
  Bench b;
  for (int i = 0; i < 1000; ++i) EXPECT_NEAR(b.step(0.0).body_force_n, 0.0, 1e-9);
  EXPECT_TRUE(b.obs.estimate().valid);
}

TEST(DisturbanceObserver, a_constant_push_is_followed_as_a_first_order_lag_of_the_bandwidth) {
  Bench b;
  b.step(0.0);
  const double tau_s = 1.0 / (2.0 * std::numbers::pi * 10.0);
  const int n_tau = static_cast<int>(std::lround(tau_s / kDt));
  double f = 0.0;
  for (int i = 0; i < n_tau; ++i) f = b.step(10.0).body_force_n;
  EXPECT_NEAR(f, 10.0 * (1.0 - std::exp(-1.0)), 0.5) << "63 % after one time constant";
  for (int i = 0; i < 200; ++i) f = b.step(10.0).body_force_n;
  EXPECT_NEAR(f, 10.0, 0.05);
  EXPECT_NEAR(b.obs.estimate().wheel_torque_residual_nm, 0.0, 0.01);
  EXPECT_NEAR(b.obs.estimate().com_height_above_axle_m, 0.30, 1e-12);
  for (int i = 0; i < 300; ++i) f = b.step(0.0).body_force_n;
  EXPECT_NEAR(f, 0.0, 0.05) << "back to zero after the push";
}

TEST(DisturbanceObserver, a_commanded_acceleration_is_not_reported_as_disturbance) {
  Bench b;
  b.xdd_ref = 1.5;
  double worst = 0.0;
  for (int i = 0; i < 700; ++i) worst = std::max(worst, std::abs(b.step(0.0).body_force_n));
  b.xdd_ref = 0.0;  // hold 1.05 m/s
  for (int i = 0; i < 1500; ++i) worst = std::max(worst, std::abs(b.step(0.0).body_force_n));
  EXPECT_GT(b.q(2), 0.9) << "the robot accelerated to ~1 m/s";
  EXPECT_LT(worst, 0.05);
}

TEST(DisturbanceObserver, an_unmodelled_wheel_torque_goes_to_the_residual_not_to_the_force) {
  Bench b;
  b.step(0.0);
  double f = 0.0;
  for (int i = 0; i < 500; ++i) f = b.step(0.0, 0.3).body_force_n;  // friction-sized torque error
  EXPECT_NEAR(f, 0.0, 0.02);
  EXPECT_NEAR(b.obs.estimate().wheel_torque_residual_nm, 0.3, 0.01);
}

TEST(DisturbanceObserver, an_invalid_step_restarts_it_from_zero) {
  Bench b;
  for (int i = 0; i < 300; ++i) b.step(10.0);
  sc::DisturbanceInput bad;
  EXPECT_FALSE(b.obs.update(bad, kDt).valid);
  EXPECT_EQ(b.obs.estimate().body_force_n, 0.0);
  EXPECT_NEAR(b.step(10.0).body_force_n, 0.0, 1e-9)
      << "the first valid step after a restart starts from zero";
}

TEST(DisturbanceObserver, config_out_of_range_names_the_field_in_code_and_in_yaml) {
  sc::DisturbanceObserverConfig c;
  c.bandwidth_hz = 0.1;
  try {
    c.validate(kDt);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "control.disturbance.bandwidth_hz: must be in [0.5, 100] (got 0.1)");
  }
  c.bandwidth_hz = 90.0;  // 2 pi 90 Hz x 1.2 ms = 0.68 > 0.5
  EXPECT_THROW(c.validate(1.0 / 833.0), std::invalid_argument);
  auto s =
      satyrr::config::ConfigSection::load_string("disturbance:\n  bandwidth_hz: 200\n", "t.yaml");
  EXPECT_THROW(sc::parse_control_config(s, sc::RobotModel{}), satyrr::config::ConfigError);
  auto u = satyrr::config::ConfigSection::load_string("disturbance:\n  gain: 2\n", "t.yaml");
  EXPECT_THROW(sc::parse_control_config(u, sc::RobotModel{}), satyrr::config::ConfigError);
}
