#include "satyrr/robot/control/wip_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "satyrr/robot/control/discretise.hpp"

namespace sc = satyrr::robot::control;

namespace {

void expect_linearisation_matches_finite_differences(const sc::WipParams& p) {
  const sc::LinearWip lin = sc::linearise_wip(p);
  const double h = 1e-6;
  for (int j = 0; j < 4; ++j) {
    sc::WipState dq = sc::WipState::Zero();
    dq(j) = h;
    const sc::WipState col =
        (sc::wip_derivative(p, dq, 0.0) - sc::wip_derivative(p, -dq, 0.0)) / (2 * h);
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(lin.a(i, j), col(i), 1e-6 * (1.0 + std::abs(col(i))))
          << "A(" << i << "," << j << ") analytic vs central difference";
    }
  }
  const sc::WipState colb = (sc::wip_derivative(p, sc::WipState::Zero(), h) -
                             sc::wip_derivative(p, sc::WipState::Zero(), -h)) /
                            (2 * h);
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(lin.b(i), colb(i), 1e-6 * (1.0 + std::abs(colb(i)))) << "B(" << i << ")";
}

}  // namespace

TEST(WipModel, linearisation_matches_finite_differences_with_and_without_reaction_torque) {
  sc::RobotModel m;
  sc::WipParams p = sc::wip_params(m);
  expect_linearisation_matches_finite_differences(p);
  p.reaction = 0.0;
  expect_linearisation_matches_finite_differences(p);
}

TEST(WipModel, forward_lean_falls_forward_and_forward_force_tips_body_back) {
  const sc::WipParams p = sc::wip_params(sc::RobotModel{});
  sc::WipState q = sc::WipState::Zero();
  q(1) = 0.05;  // leaning toward +x
  const Eigen::Vector2d acc = sc::wip_accelerations(p, q, 0.0);
  EXPECT_GT(acc(1), 0.0) << "gravity must increase a forward lean (theta positive forward)";
  EXPECT_LT(acc(0), 0.0) << "a falling body pushes the unactuated wheel backwards";
  const Eigen::Vector2d push = sc::wip_accelerations(p, sc::WipState::Zero(), 10.0);
  EXPECT_GT(push(0), 0.0) << "positive wheel force accelerates the wheel forward";
  EXPECT_LT(push(1), 0.0) << "driving the wheel forward tips the body backward";
}

TEST(WipModel, acc_eqn_lean_is_an_equilibrium_of_eq1_as_printed) {
  // Sign convention check of accEqn: with c = 0, leaning by th_d with u = m_x g th_d keeps
  // the lean (thdd ~ 0) and accelerates the wheel at ~g th_d.
  sc::WipParams p = sc::wip_params(sc::RobotModel{});
  p.reaction = 0.0;
  const double th_d = 0.02;
  const double a = sc::acc_eqn_mps2(p, th_d, 0.0);
  sc::WipState q = sc::WipState::Zero();
  q(1) = th_d;
  const Eigen::Vector2d acc = sc::wip_accelerations(p, q, p.m_x() * a);
  EXPECT_NEAR(acc(0), p.gravity_mps2 * th_d, 0.01 * p.gravity_mps2 * th_d);
  EXPECT_NEAR(acc(1), 0.0, 0.01);
}

TEST(Discretise, zoh_of_double_integrator_is_exact) {
  Eigen::MatrixXd a(2, 2);
  a << 0, 1, 0, 0;
  Eigen::MatrixXd b(2, 1);
  b << 0, 1;
  const double t = 0.0012;
  const sc::DiscreteSystem d = sc::zoh_discretise(a, b, t);
  EXPECT_NEAR(d.a(0, 1), t, 1e-15);
  EXPECT_NEAR(d.b(0, 0), t * t / 2, 1e-15);
  EXPECT_NEAR(d.b(1, 0), t, 1e-15);
}

TEST(Discretise, matrix_exponential_of_rotation_generator_and_large_norm) {
  Eigen::MatrixXd w(2, 2);
  const double angle = 7.0;  // needs scaling and squaring
  w << 0, -angle, angle, 0;
  const Eigen::MatrixXd e = sc::matrix_exponential(w);
  EXPECT_NEAR(e(0, 0), std::cos(angle), 1e-12);
  EXPECT_NEAR(e(1, 0), std::sin(angle), 1e-12);
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(2, 2);
  d(0, 0) = 3.0;
  d(1, 1) = -20.0;
  const Eigen::MatrixXd ed = sc::matrix_exponential(d);
  EXPECT_NEAR(ed(0, 0) / std::exp(3.0), 1.0, 1e-12);
  EXPECT_NEAR(ed(1, 1) / std::exp(-20.0), 1.0, 1e-10);
}

TEST(Discretise, zoh_of_wip_matches_fine_euler_integration) {
  const sc::LinearWip lin = sc::linearise_wip(sc::wip_params(sc::RobotModel{}));
  const double t = 1.0 / 833.0;
  const sc::DiscreteSystem d = sc::zoh_discretise(lin.a, lin.b, t);
  Eigen::Vector4d x(0.1, 0.05, -0.2, 0.3);
  const double u = 3.0;
  Eigen::Vector4d xi = x;
  const int n = 20000;
  for (int i = 0; i < n; ++i) xi += (lin.a * xi + lin.b * u) * (t / n);
  const Eigen::Vector4d xd = d.a * x + d.b * u;
  EXPECT_LT((xd - xi).norm(), 1e-8) << "ZOH step vs fine integration";
}
