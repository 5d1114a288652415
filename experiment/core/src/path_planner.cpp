#include "satyrr/experiment/path_planner.hpp"

#include <algorithm>
#include <cmath>

namespace satyrr::experiment {

PathPlanner::PathPlanner(const Course& course, const PlannerParams& params) noexcept
    : course_(course), p_(params) {
  auto add = [&](double x, double y) {
    const auto i = static_cast<std::size_t>(n_);
    px_[i] = x;
    py_[i] = y;
    s_[i] = n_ == 0 ? 0.0 : s_[i - 1] + std::hypot(x - px_[i - 1], y - py_[i - 1]);
    ++n_;
  };
  add(0.0, 0.0);
  for (int i = 0; i < course.cone_count; ++i) {
    const Cone& c = course.cones[static_cast<std::size_t>(i)];
    const int side = c.pass_side != 0 ? c.pass_side : (c.y_m > 0.0 ? -1 : 1);
    // A short straight beside the cone: pure pursuit cuts the corners before and after it,
    // not the one at the cone.
    add(c.x_m - p_.gate_half_length_m, c.y_m + side * p_.gate_offset_m);
    add(c.x_m + p_.gate_half_length_m, c.y_m + side * p_.gate_offset_m);
  }
  add(course.finish_x_m, 0.0);
  add(course.finish_x_m + p_.run_out_m, 0.0);
}

void PathPlanner::at(double s, double& x, double& y) const noexcept {
  s = std::clamp(s, 0.0, length_m());
  int i = 1;
  while (i < n_ - 1 && s_[static_cast<std::size_t>(i)] < s) ++i;
  const auto a = static_cast<std::size_t>(i - 1), b = static_cast<std::size_t>(i);
  const double seg = s_[b] - s_[a];
  const double u = seg > 0.0 ? (s - s_[a]) / seg : 0.0;
  x = px_[a] + u * (px_[b] - px_[a]);
  y = py_[a] + u * (py_[b] - py_[a]);
}

double PathPlanner::turn_ahead_per_m(double s0) const noexcept {
  // The largest heading change per metre among the corners within preview_m ahead, a corner's
  // turn spread over the lookahead (what pure pursuit makes of it).
  double k = 0.0;
  for (int i = 1; i < n_ - 1; ++i) {
    const auto c = static_cast<std::size_t>(i);
    if (s_[c] < s0 - p_.lookahead_m || s_[c] > s0 + p_.preview_m) continue;
    const double h1 = std::atan2(py_[c] - py_[c - 1], px_[c] - px_[c - 1]);
    const double h2 = std::atan2(py_[c + 1] - py_[c], px_[c + 1] - px_[c]);
    double d = std::remainder(h2 - h1, 2.0 * 3.14159265358979);
    k = std::max(k, std::abs(d) / p_.lookahead_m);
  }
  return k;
}

PlanOutput PathPlanner::plan(const PlannerPose& pose) const noexcept {
  PlanOutput o;
  o.past_line = pose.x_m >= course_.finish_x_m;
  if (o.past_line) return o;
  // Closest point on the polyline (arc length).
  double best_d = 1e18, best_s = 0.0;
  for (int i = 1; i < n_; ++i) {
    const auto a = static_cast<std::size_t>(i - 1), b = static_cast<std::size_t>(i);
    const double dx = px_[b] - px_[a], dy = py_[b] - py_[a];
    const double len2 = dx * dx + dy * dy;
    const double u =
        len2 > 0.0
            ? std::clamp(((pose.x_m - px_[a]) * dx + (pose.y_m - py_[a]) * dy) / len2, 0.0, 1.0)
            : 0.0;
    const double d = std::hypot(pose.x_m - px_[a] - u * dx, pose.y_m - py_[a] - u * dy);
    if (d < best_d) {
      best_d = d;
      best_s = s_[a] + u * (s_[b] - s_[a]);
    }
  }
  double tx = 0.0, ty = 0.0;
  at(best_s + p_.lookahead_m, tx, ty);
  const double alpha = std::remainder(std::atan2(ty - pose.y_m, tx - pose.x_m) - pose.yaw_rad,
                                      2.0 * 3.14159265358979);
  const double dist = std::max(std::hypot(tx - pose.x_m, ty - pose.y_m), 1e-3);
  o.curvature_per_m = 2.0 * std::sin(alpha) / dist;
  const double k_ahead = std::max(turn_ahead_per_m(best_s), std::abs(o.curvature_per_m));
  o.speed_mps = p_.cruise_speed_mps;
  if (k_ahead > 1e-6)
    o.speed_mps = std::min(o.speed_mps, std::sqrt(p_.lateral_accel_mps2 / k_ahead));
  o.yaw_rate_radps = o.speed_mps * o.curvature_per_m;
  return o;
}

}  // namespace satyrr::experiment
