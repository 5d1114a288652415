#pragma once
// Torso pose from the two linear actuators on passive gimbals.
//
// HMI frame: origin at the force plate's surface centre, x forward, y left, z up. The harness
// on the operator's torso is a bar of half-width w centred on the torso point
// T(q) = T0 + (p_x, 0, 0); it twists by gamma_h about +z. Actuator i (0 = left, s = +1;
// 1 = right, s = -1) runs from its gimbal centre b_i to the harness point
//   a_i(q) = T(q) + Rz(gamma_h) (0, s w, 0) = (x0 + p_x - s w sin g, s w cos g, z0),
// so l_i = |a_i - b_i|, and the 2x2 Jacobian J = dl/dq, q = (p_x, gamma_h), with
//   dl_i/dp_x = e_i . (1, 0, 0),  dl_i/dg = e_i . (-s w cos g, -s w sin g, 0),
// e_i = (a_i - b_i)/l_i. Actuator forces f (N, positive pushing the harness away from the
// base) give the generalised force tau = J^T f = (F_x in N, M_z in N m).
// The model assumes the torso point keeps its height and lateral position (two lengths
// resolve two coordinates); the forward solution is Newton's method, warm-started.
// Parsed from YAML by satyrr::hmi_core_config (satyrr/hmi/hmi_config_yaml.hpp).
#include <Eigen/Dense>
#include <array>
#include <cstddef>

#include "satyrr/common/config_fields.hpp"
#include "satyrr/common/range.hpp"

namespace satyrr::hmi {

struct TorsoGeometry {
  Eigen::Vector3d rest_point_m{0.0, 0.0, 1.0};  // T0
  double harness_half_width_m = 0.15;           // w
  std::array<Eigen::Vector3d, 2> base_m{Eigen::Vector3d(-0.6, 0.25, 1.0),
                                        Eigen::Vector3d(-0.6, -0.25, 1.0)};
  std::array<double, 2> min_length_m{0.35, 0.35};
  std::array<double, 2> max_length_m{0.90, 0.90};

  // Ranges, strokes, and the rest pose inside the strokes and non-singular (TorsoKinematics);
  // throws std::invalid_argument naming the field ("torso.actuators[1].base_m[0]") and the value.
  void validate() const;
};

// The field table of the `torso:` section (satyrr/common/config_fields.hpp): each key once;
// the member initialisers are the defaults.
template <class V, fields::Of<TorsoGeometry> C>
void visit_fields(V& v, C& c) {
  v.numbers("rest_point_m", c.rest_point_m, Range::closed(-3.0, 3.0),
            "torso point (harness centre) of the upright operator, T0");
  v.number("harness_half_width_m", c.harness_half_width_m, Range{0.0, 0.5, false, true},
           "half-width w of the harness bar");
  v.list("actuators", 2, {"needs exactly 2 actuators (left, right)"},
         "the two linear actuators: left, right", [&c](auto& e, std::size_t i) {
           e.numbers("base_m", c.base_m[i], Range::closed(-3.0, 3.0),
                     "gimbal centre behind the operator");
           e.number("min_length_m", c.min_length_m[i], Range::positive(), "stroke: shortest");
           e.number("max_length_m", c.max_length_m[i], Range::positive(), "stroke: longest");
         });
}

// Each stroke, then the rest pose inside the strokes and non-singular (TorsoKinematics).
void check_rules(const TorsoGeometry& c, const fields::RuleCheck& r);

class TorsoKinematics {
 public:
  // Throws std::invalid_argument when the Jacobian is singular at the rest pose or the rest
  // lengths are outside the actuators' stroke.
  explicit TorsoKinematics(const TorsoGeometry& g);

  Eigen::Vector2d lengths(const Eigen::Vector2d& q) const noexcept;
  Eigen::Matrix2d jacobian(const Eigen::Vector2d& q) const noexcept;
  Eigen::Vector3d torso_point(const Eigen::Vector2d& q) const noexcept;
  // Forward kinematics: q from measured lengths, starting from q_inout. False (q_inout kept)
  // when a length is outside the stroke, not finite, or Newton does not converge.
  bool solve(const Eigen::Vector2d& lengths_m, Eigen::Vector2d& q_inout) const noexcept;
  const TorsoGeometry& geometry() const noexcept { return g_; }

 private:
  TorsoGeometry g_;
};

}  // namespace satyrr::hmi
