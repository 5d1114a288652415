#pragma once
// The pilot's plan through a course (pure): a polyline from the start through one gate per
// cone (the cone's position offset to its pass side by gate_offset_m) to the finish line and
// run_out_m beyond, followed by pure pursuit on the pilot's (delayed) estimate of the pose:
//   target point: lookahead_m ahead along the polyline of the closest point;
//   curvature     kappa = 2 sin(alpha) / lookahead_m   (alpha: bearing of the target point);
//   speed         v = min(cruise_speed_mps, sqrt(lateral_accel_mps2 / |kappa_ahead|)), where
//                 kappa_ahead is the largest turn of the path within preview_m ahead;
//   yaw rate      r = v kappa.
// After the finish line the plan is a stop (v = 0, r = 0): the pilot brakes and holds.
#include <array>

#include "satyrr/common/config_fields.hpp"
#include "satyrr/common/range.hpp"
#include "satyrr/experiment/course.hpp"

namespace satyrr::experiment {

struct PlannerParams {
  double cruise_speed_mps = 1.4;    // the speed the pilot aims for on a free path
  double lateral_accel_mps2 = 1.0;  // the turn speed the pilot accepts: v^2 kappa below this
  double lookahead_m = 0.6;
  double preview_m = 1.0;
  double gate_offset_m = 0.45;      // from the cone's centre to the gate the pilot aims through
  double gate_half_length_m = 0.2;  // the gate is a straight this long either side of the cone
  double run_out_m = 2.0;           // the path continues this far beyond the line
};

// The field table of a pilot's `planner:` section (satyrr/common/config_fields.hpp).
template <class V, fields::Of<PlannerParams> C>
void visit_fields(V& v, C& c) {
  v.number("cruise_speed_mps", c.cruise_speed_mps, Range::closed(0.05, 3.0),
           "the speed the pilot aims for on a free path");
  v.number("lateral_accel_mps2", c.lateral_accel_mps2, Range::closed(0.05, 10.0),
           "the turn speed the pilot accepts: v^2 kappa below this");
  v.number("lookahead_m", c.lookahead_m, Range::closed(0.1, 5.0),
           "pure pursuit's target point this far ahead along the path");
  v.number("preview_m", c.preview_m, Range::closed(0.0, 5.0),
           "the sharpest turn within this far ahead sets the speed");
  v.number("gate_offset_m", c.gate_offset_m, Range::closed(0.0, 2.0),
           "from the cone's centre to the gate the pilot aims through");
  v.number("gate_half_length_m", c.gate_half_length_m, Range::closed(0.0, 1.0),
           "the gate is a straight this long either side of the cone");
  v.number("run_out_m", c.run_out_m, Range::closed(0.0, 10.0),
           "the path continues this far beyond the line");
}

struct PlannerPose {
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
};

struct PlanOutput {
  double speed_mps = 0.0;
  double yaw_rate_radps = 0.0;
  double curvature_per_m = 0.0;
  bool past_line = false;
};

class PathPlanner {
 public:
  PathPlanner(const Course& course, const PlannerParams& params) noexcept;
  PlanOutput plan(const PlannerPose& pose) const noexcept;
  int point_count() const noexcept { return n_; }
  double point_x(int i) const noexcept { return px_[static_cast<std::size_t>(i)]; }
  double point_y(int i) const noexcept { return py_[static_cast<std::size_t>(i)]; }
  double length_m() const noexcept { return s_[static_cast<std::size_t>(n_ - 1)]; }

 private:
  // The point at arc length s along the polyline.
  void at(double s, double& x, double& y) const noexcept;
  double turn_ahead_per_m(double s0) const noexcept;
  static constexpr int kMax = 2 * kMaxCones + 4;
  Course course_;
  PlannerParams p_;
  int n_ = 0;
  std::array<double, kMax> px_{}, py_{}, s_{};
};

}  // namespace satyrr::experiment
