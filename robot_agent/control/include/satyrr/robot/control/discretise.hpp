#pragma once
// Zero-order-hold discretisation: with the augmented matrix
//   M = [A B; 0 0] * T,   expm(M) = [Ad Bd; 0 I]
// x[k+1] = Ad x[k] + Bd u[k] holds exactly for u constant over each period T.
#include <Eigen/Dense>

namespace satyrr::robot::control {

struct DiscreteSystem {
  Eigen::MatrixXd a;
  Eigen::MatrixXd b;
};

// Throws std::invalid_argument on inconsistent shapes or a non-positive period.
DiscreteSystem zoh_discretise(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double period_s);

// Matrix exponential by scaling and squaring with a degree-13 Pade approximant (Higham 2005).
Eigen::MatrixXd matrix_exponential(const Eigen::MatrixXd& m);

}  // namespace satyrr::robot::control
