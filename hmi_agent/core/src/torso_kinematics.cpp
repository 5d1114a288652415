#include "satyrr/hmi/torso_kinematics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "satyrr/common/field_check.hpp"

namespace satyrr::hmi {
namespace {
constexpr double kSide[2] = {1.0, -1.0};
constexpr int kMaxIterations = 8;
constexpr double kToleranceM = 1e-10;
}  // namespace

TorsoKinematics::TorsoKinematics(const TorsoGeometry& g) : g_(g) {
  const Eigen::Vector2d rest = lengths(Eigen::Vector2d::Zero());
  for (int i = 0; i < 2; ++i)
    if (rest(i) < g_.min_length_m[static_cast<std::size_t>(i)] ||
        rest(i) > g_.max_length_m[static_cast<std::size_t>(i)])
      throw std::invalid_argument("torso rest pose puts an actuator outside its stroke");
  const Eigen::Matrix2d j = jacobian(Eigen::Vector2d::Zero());
  const Eigen::JacobiSVD<Eigen::Matrix2d> svd(j);
  if (!(svd.singularValues()(1) > 1e-3 * svd.singularValues()(0)))
    throw std::invalid_argument("torso actuator geometry is singular at the rest pose");
}

Eigen::Vector3d TorsoKinematics::torso_point(const Eigen::Vector2d& q) const noexcept {
  return g_.rest_point_m + Eigen::Vector3d(q(0), 0.0, 0.0);
}

Eigen::Vector2d TorsoKinematics::lengths(const Eigen::Vector2d& q) const noexcept {
  Eigen::Vector2d l;
  const double w = g_.harness_half_width_m, c = std::cos(q(1)), s = std::sin(q(1));
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d a =
        torso_point(q) + Eigen::Vector3d(-kSide[i] * w * s, kSide[i] * w * c, 0.0);
    l(i) = (a - g_.base_m[static_cast<std::size_t>(i)]).norm();
  }
  return l;
}

Eigen::Matrix2d TorsoKinematics::jacobian(const Eigen::Vector2d& q) const noexcept {
  Eigen::Matrix2d j;
  const double w = g_.harness_half_width_m, c = std::cos(q(1)), s = std::sin(q(1));
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d a =
        torso_point(q) + Eigen::Vector3d(-kSide[i] * w * s, kSide[i] * w * c, 0.0);
    const Eigen::Vector3d d = a - g_.base_m[static_cast<std::size_t>(i)];
    const Eigen::Vector3d e = d / d.norm();
    j(i, 0) = e.x();
    j(i, 1) = e.dot(Eigen::Vector3d(-kSide[i] * w * c, -kSide[i] * w * s, 0.0));
  }
  return j;
}

bool TorsoKinematics::solve(const Eigen::Vector2d& lengths_m,
                            Eigen::Vector2d& q_inout) const noexcept {
  for (int i = 0; i < 2; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!std::isfinite(lengths_m(i)) || lengths_m(i) < g_.min_length_m[k] ||
        lengths_m(i) > g_.max_length_m[k])
      return false;
  }
  Eigen::Vector2d q = q_inout;
  if (!q.allFinite()) q.setZero();
  for (int it = 0; it < kMaxIterations; ++it) {
    const Eigen::Vector2d r = lengths(q) - lengths_m;
    if (r.cwiseAbs().maxCoeff() < kToleranceM) {
      q_inout = q;
      return true;
    }
    const Eigen::Matrix2d j = jacobian(q);
    const double det = j.determinant();
    if (!(std::fabs(det) > 1e-9)) return false;
    q -= j.inverse() * r;
  }
  if ((lengths(q) - lengths_m).cwiseAbs().maxCoeff() < 1e-7) {
    q_inout = q;
    return true;
  }
  return false;
}

void TorsoGeometry::validate() const { fields::validate_fields(*this, FieldCheck("torso")); }

void check_rules(const TorsoGeometry& c, const fields::RuleCheck& r) {
  for (std::size_t i = 0; i < 2; ++i) {
    r.require(c.max_length_m[i] > c.min_length_m[i],
              "actuators[" + std::to_string(i) + "].max_length_m", "must exceed min_length_m");
  }
  try {
    const TorsoKinematics check(c);
  } catch (const std::invalid_argument& e) {
    r.require(false, "actuators", e.what());
  }
}

}  // namespace satyrr::hmi
