#pragma once
// Discrete algebraic Riccati equation and the discrete LQR.
//
//   P = A'PA - A'PB (R + B'PB)^-1 B'PA + Q,   K = (R + B'PB)^-1 B'PA,   u = -K x
//
// Solved by the structure-preserving doubling algorithm (Chu, Fan, Lin 2005):
//   W_k = I + G_k H_k,  A_{k+1} = A_k W_k^-1 A_k,  G_{k+1} = G_k + A_k W_k^-1 G_k A_k',
//   H_{k+1} = H_k + A_k' H_k W_k^-1 A_k,   A_0 = A, G_0 = B R^-1 B', H_0 = Q,  H_k -> P,
// which converges quadratically even when A is close to I (fast sampling), followed by the
// relative residual ||A'PA - P - A'PB(R+B'PB)^-1 B'PA + Q|| / max(1, ||P||) (Frobenius).
#include <Eigen/Dense>

namespace satyrr::robot::control {

struct DareResult {
  Eigen::MatrixXd p;
  Eigen::MatrixXd k;
  double residual = 0.0;  // relative, see above
  int iterations = 0;
  bool converged = false;
};

struct DareOptions {
  int max_iterations = 100;
  double tolerance = 1e-12;    // relative change of H between doubling steps
  double max_residual = 1e-9;  // solve_dare_or_throw throws above this
};

// Never throws on non-convergence: check `converged` and `residual`. Throws
// std::invalid_argument on inconsistent shapes or a non-positive-definite R.
DareResult solve_dare(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& q,
                      const Eigen::MatrixXd& r, const DareOptions& options = {});

// Relative residual of a candidate P (as defined above).
double dare_residual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& q,
                     const Eigen::MatrixXd& r, const Eigen::MatrixXd& p);

// Setup helper: throws std::runtime_error naming iterations and residual when the solver did
// not converge or the residual is above options.max_residual.
DareResult solve_dare_or_throw(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                               const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                               const DareOptions& options = {});

}  // namespace satyrr::robot::control
