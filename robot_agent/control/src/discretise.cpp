#include "satyrr/robot/control/discretise.hpp"

#include <cmath>
#include <stdexcept>

namespace satyrr::robot::control {

Eigen::MatrixXd matrix_exponential(const Eigen::MatrixXd& m) {
  if (m.rows() != m.cols()) throw std::invalid_argument("matrix_exponential: matrix not square");
  // Pade(13) coefficients (Higham, "The scaling and squaring method for the matrix
  // exponential revisited", 2005), with theta_13 = 5.37.
  static constexpr double kB[] = {64764752532480000.0,
                                  32382376266240000.0,
                                  7771770303897600.0,
                                  1187353796428800.0,
                                  129060195264000.0,
                                  10559470521600.0,
                                  670442572800.0,
                                  33522128640.0,
                                  1323241920.0,
                                  40840800.0,
                                  960960.0,
                                  16380.0,
                                  182.0,
                                  1.0};
  const double norm = m.cwiseAbs().colwise().sum().maxCoeff();
  int squarings = 0;
  if (norm > 5.37) squarings = static_cast<int>(std::ceil(std::log2(norm / 5.37)));
  const Eigen::MatrixXd a = m / std::pow(2.0, squarings);
  const auto n = a.rows();
  const Eigen::MatrixXd id = Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd a2 = a * a;
  const Eigen::MatrixXd a4 = a2 * a2;
  const Eigen::MatrixXd a6 = a4 * a2;
  const Eigen::MatrixXd u = a * (a6 * (kB[13] * a6 + kB[11] * a4 + kB[9] * a2) + kB[7] * a6 +
                                 kB[5] * a4 + kB[3] * a2 + kB[1] * id);
  const Eigen::MatrixXd v = a6 * (kB[12] * a6 + kB[10] * a4 + kB[8] * a2) + kB[6] * a6 +
                            kB[4] * a4 + kB[2] * a2 + kB[0] * id;
  Eigen::MatrixXd r = (v - u).partialPivLu().solve(v + u);
  for (int i = 0; i < squarings; ++i) r = r * r;
  return r;
}

DiscreteSystem zoh_discretise(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double period_s) {
  if (a.rows() != a.cols() || b.rows() != a.rows()) {
    throw std::invalid_argument("zoh_discretise: A must be n x n and B n x m");
  }
  if (!(period_s > 0.0)) throw std::invalid_argument("zoh_discretise: period must be > 0");
  const auto n = a.rows();
  const auto k = b.cols();
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(n + k, n + k);
  aug.topLeftCorner(n, n) = a * period_s;
  aug.topRightCorner(n, k) = b * period_s;
  const Eigen::MatrixXd e = matrix_exponential(aug);
  return {e.topLeftCorner(n, n), e.topRightCorner(n, k)};
}

}  // namespace satyrr::robot::control
