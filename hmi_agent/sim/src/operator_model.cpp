#include "satyrr/hmi_sim/operator_model.hpp"

#include <algorithm>
#include <cmath>

namespace satyrr::hmi_sim {
namespace {

constexpr double kGravity = 9.81;

template <typename Map>
double invert(const Map& map, double output) {
  double lo = -map.input_max;
  double hi = map.input_max;
  if (output >= map(hi)) return hi;
  if (output <= map(lo)) return lo;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (map(mid) < output ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double invert_two_slope(const TwoSlopeMap& map, double output) { return invert(map, output); }
double invert_tilt(const TiltMap& map, double output) { return invert(map, output); }

double operator_lean_target_m(const OperatorGoalConfig& goal, const PilotProfile& pilot,
                              const OperatorView& view) {
  if (!goal.enabled || !view.robot_valid || !view.robot_driving) return 0.0;
  const double left_m = goal.distance_m - view.position_m;
  double v_des =
      std::clamp(goal.approach_gain_per_s * left_m, -goal.cruise_speed_mps, goal.cruise_speed_mps);
  if (std::abs(left_m) < goal.arrive_tolerance_m) v_des = 0.0;
  if (pilot.mapping == MappingMode::kVelocity) {
    if (v_des == 0.0) return 0.0;
    return invert_two_slope(pilot.velocity, v_des);
  }
  // Acceleration mapping: the robot can only brake at g * theta_R_max, so the operator plans
  // the stop like a driver: no faster than the speed it can shed in the distance left
  // (at 60 % of the maximum deceleration, keeping a margin), then asks for the acceleration
  // that closes the speed error.
  const double brake_mps2 = 0.6 * kGravity * pilot.tilt.output_max;
  const double v_brake = std::sqrt(2.0 * brake_mps2 * std::abs(left_m));
  v_des = std::clamp(v_des, -v_brake, v_brake);
  const double tilt_r = (goal.speed_gain_per_s * (v_des - view.velocity_mps)) / kGravity;
  if (std::abs(left_m) < goal.arrive_tolerance_m && std::abs(view.velocity_mps) < 0.05) return 0.0;
  const double theta_h = invert_tilt(pilot.tilt, tilt_r);
  return pilot.pivot_height_m * std::tan(theta_h);
}

}  // namespace satyrr::hmi_sim
