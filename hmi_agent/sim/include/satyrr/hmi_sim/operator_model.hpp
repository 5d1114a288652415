#pragma once
// A simulated operator who watches the robot (as the paper's pilots did through FPV
// goggles) and leans to bring it to a mark: a desired speed from the distance left, turned
// into a lean through the inverse of the pilot's own mapping. It sets the simulated pilot
// body's target; the body's lag, the raw sensors, the CoP/kinematics and the mapping then
// run exactly as with a human. Pure: robot state in, lean target out; no allocation.
#include "satyrr/hmi/operator_view.hpp"
#include "satyrr/hmi/pilot_profile.hpp"

namespace satyrr::hmi_sim {

using hmi::MappingMode;
using hmi::OperatorView;
using hmi::PilotProfile;
using hmi::TiltMap;
using hmi::TwoSlopeMap;

struct OperatorGoalConfig {
  bool enabled = false;
  double distance_m = 4.0;           // the mark, from where the robot started
  double cruise_speed_mps = 0.8;     // the operator's chosen speed on the way
  double approach_gain_per_s = 1.0;  // desired speed = gain x distance left (capped at cruise)
  double speed_gain_per_s = 1.5;     // acceleration mapping: desired accel = gain x speed error
  double arrive_tolerance_m = 0.03;  // closer than this: stand upright
};

// Lean target (torso p_x in m) for the pilot body.
double operator_lean_target_m(const OperatorGoalConfig& goal, const PilotProfile& pilot,
                              const OperatorView& view);

// Inverse of a monotone mapping by bisection over [-input_max, input_max] (clamped).
double invert_two_slope(const TwoSlopeMap& map, double output);
double invert_tilt(const TiltMap& map, double output);

}  // namespace satyrr::hmi_sim
