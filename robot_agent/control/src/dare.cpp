#include "satyrr/robot/control/dare.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace satyrr::robot::control {

namespace {

void check_shapes(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& q,
                  const Eigen::MatrixXd& r) {
  const auto n = a.rows();
  if (a.cols() != n || b.rows() != n || q.rows() != n || q.cols() != n || r.rows() != b.cols() ||
      r.cols() != b.cols()) {
    throw std::invalid_argument("solve_dare: need A n x n, B n x m, Q n x n, R m x m");
  }
  Eigen::LLT<Eigen::MatrixXd> llt(r);
  if (llt.info() != Eigen::Success)
    throw std::invalid_argument("solve_dare: R must be positive definite");
}

Eigen::MatrixXd gain(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& r,
                     const Eigen::MatrixXd& p) {
  const Eigen::MatrixXd s = r + b.transpose() * p * b;
  return s.ldlt().solve(b.transpose() * p * a);
}

}  // namespace

double dare_residual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& q,
                     const Eigen::MatrixXd& r, const Eigen::MatrixXd& p) {
  const Eigen::MatrixXd k = gain(a, b, r, p);
  const Eigen::MatrixXd res = a.transpose() * p * a - p - a.transpose() * p * b * k + q;
  return res.norm() / std::max(1.0, p.norm());
}

DareResult solve_dare(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& q,
                      const Eigen::MatrixXd& r, const DareOptions& options) {
  check_shapes(a, b, q, r);
  const auto n = a.rows();
  const Eigen::MatrixXd id = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd ak = a;
  Eigen::MatrixXd gk = b * r.ldlt().solve(b.transpose());
  Eigen::MatrixXd hk = q;
  DareResult out;
  for (int it = 1; it <= options.max_iterations; ++it) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> w(id + gk * hk);
    const Eigen::MatrixXd w_inv_a = w.solve(ak);  // W^-1 A
    const Eigen::MatrixXd w_inv_g = w.solve(gk);  // W^-1 G
    const Eigen::MatrixXd h_next = hk + ak.transpose() * hk * w_inv_a;
    gk = gk + ak * w_inv_g * ak.transpose();
    ak = ak * w_inv_a;
    const double change = (h_next - hk).norm() / std::max(1.0, h_next.norm());
    hk = 0.5 * (h_next + h_next.transpose());
    out.iterations = it;
    if (!hk.allFinite()) break;
    if (change < options.tolerance) {
      out.converged = true;
      break;
    }
  }
  out.p = hk;
  if (hk.allFinite()) {
    out.k = gain(a, b, r, hk);
    out.residual = dare_residual(a, b, q, r, hk);
  } else {
    out.converged = false;
    out.k = Eigen::MatrixXd::Zero(b.cols(), n);
    out.residual = std::numeric_limits<double>::infinity();
  }
  return out;
}

DareResult solve_dare_or_throw(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                               const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                               const DareOptions& options) {
  DareResult res = solve_dare(a, b, q, r, options);
  if (!res.converged || !(res.residual <= options.max_residual)) {
    throw std::runtime_error("DARE did not converge: " + std::to_string(res.iterations) +
                             " iterations, relative residual " + std::to_string(res.residual) +
                             " (limit " + std::to_string(options.max_residual) +
                             "); check that (A, B) is stabilisable and Q, R are sensible");
  }
  return res;
}

}  // namespace satyrr::robot::control
