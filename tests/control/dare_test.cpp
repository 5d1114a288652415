#include "satyrr/robot/control/dare.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace sc = satyrr::robot::control;

namespace {
Eigen::MatrixXd scalar(double v) { return Eigen::MatrixXd::Constant(1, 1, v); }

// b^2 p^2 + (r - a^2 r - q b^2) p - q r = 0, positive root.
double scalar_dare(double a, double b, double q, double r) {
  const double c1 = r - a * a * r - q * b * b;
  return (-c1 + std::sqrt(c1 * c1 + 4 * b * b * q * r)) / (2 * b * b);
}
}  // namespace

TEST(Dare, scalar_case_matches_closed_form_and_reports_small_residual) {
  for (const double a : {0.5, 1.0, 1.0005, 2.0}) {
    const double b = 0.3, q = 2.0, r = 0.7;
    const sc::DareResult res = sc::solve_dare(scalar(a), scalar(b), scalar(q), scalar(r));
    const double p = scalar_dare(a, b, q, r);
    ASSERT_TRUE(res.converged) << "a = " << a;
    EXPECT_NEAR(res.p(0, 0), p, 1e-9 * p) << "a = " << a;
    EXPECT_NEAR(res.k(0, 0), b * p * a / (r + b * b * p), 1e-9) << "a = " << a;
    EXPECT_LT(res.residual, 1e-12) << "a = " << a;
    EXPECT_LT(std::abs(a - b * res.k(0, 0)), 1.0) << "closed loop stable, a = " << a;
  }
}

TEST(Dare, matrix_case_satisfies_riccati_and_residual_reflects_wrong_p) {
  Eigen::MatrixXd a(2, 2), b(2, 1);
  a << 1.0, 0.01, 0.05, 1.0;
  b << 0.0, 0.01;
  const Eigen::MatrixXd q = Eigen::MatrixXd::Identity(2, 2);
  const sc::DareResult res = sc::solve_dare(a, b, q, scalar(0.1));
  ASSERT_TRUE(res.converged);
  EXPECT_LT(res.residual, 1e-10);
  EXPECT_LT(sc::dare_residual(a, b, q, scalar(0.1), res.p), 1e-10);
  EXPECT_GT(sc::dare_residual(a, b, q, scalar(0.1), 1.01 * res.p), 1e-4)
      << "the residual must expose a wrong P";
}

TEST(Dare, unstabilisable_system_throws_at_setup) {
  // An unstable mode that B cannot reach: no stabilising solution.
  Eigen::MatrixXd a(2, 2), b(2, 1);
  a << 1.2, 0.0, 0.0, 0.5;
  b << 0.0, 1.0;
  EXPECT_THROW(sc::solve_dare_or_throw(a, b, Eigen::MatrixXd::Identity(2, 2), scalar(1.0)),
               std::runtime_error);
}

TEST(Dare, rejects_bad_shapes_and_indefinite_r) {
  EXPECT_THROW(sc::solve_dare(Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Ones(3, 1),
                              Eigen::MatrixXd::Identity(2, 2), scalar(1.0)),
               std::invalid_argument);
  EXPECT_THROW(sc::solve_dare(scalar(1.0), scalar(1.0), scalar(1.0), scalar(-1.0)),
               std::invalid_argument);
}
