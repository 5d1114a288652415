#pragma once
// The operator's set-point after the safety supervisor, and the reference the balance
// controller tracks.
#include <cstdint>
#include <limits>

#include "satyrr/common/teleop_setpoint.hpp"

namespace satyrr::robot::control {

// A controlled stop's deceleration and jerk limit (the safety supervisor's stop category);
// a zero field takes the generator's own velocity-mode limit.
struct StopProfile {
  double decel_mps2 = 0.0;
  double jerk_mps3 = 0.0;
};

struct ReferenceCommand {
  // velocity mode: forward_velocity_mps is the desired wheel velocity; acceleration mode:
  // tilt_des_rad is theta_R^des (forward positive) with its two derivatives; yaw rate in
  // both. arm_request is the supervisor's, not the controller's.
  TeleopSetpoint setpoint;
  // Lowers the configured top speed (the safety supervisor's cap): +inf (default) adds no
  // cap; 0, a negative value or NaN hold the speed reference at 0.
  double speed_cap_mps = std::numeric_limits<double>::infinity();
  // true: ramp xd_des to 0 with `profile`, whatever the set-point says (controlled stop,
  // balance kept). The profile also limits the approach of a lowered speed cap.
  bool stop = false;
  StopProfile profile;
  // Hip-to-wheel height to hold (m); NaN (default): the configured height_des_m. The
  // controller clamps it to its gain schedule's range and slews toward it.
  double height_m = std::numeric_limits<double>::quiet_NaN();
  // false: missing or stale command. The reference then never jumps: velocity mode holds
  // its target, acceleration mode ramps the tilt to 0 (holding the speed), yaw rate holds.
  bool valid = false;
};

// The reference state q_ref = [x_m, tilt_rad, xd_mps, tilt_rate_radps] plus feedforward.
struct Reference {
  double x_m = 0.0;
  double xd_mps = 0.0;
  double xdd_mps2 = 0.0;
  // The profile's speed. In a stop (ReferenceCommand::stop) and a lowered cap's approach it
  // is the body's (CoM's) and the wheel's xd_mps runs L tilt_rate behind it (v_com = v_wheel
  // + L thd); otherwise = xd_mps.
  double body_xd_mps = 0.0;
  double tilt_rad = 0.0;  // lean the model needs for xdd_mps2
  double tilt_rate_radps = 0.0;
  double tilt_accel_radps2 = 0.0;
  double yaw_rad = 0.0;
  double yaw_rate_radps = 0.0;
  double speed_cap_mps = 0.0;  // the cap in force this step
  bool speed_capped = false;   // xd_des held at the cap this step
};

}  // namespace satyrr::robot::control
