#pragma once
// The operator's set-point after the safety supervisor, and the reference the balance
// controller tracks.
#include <cstdint>

#include "satyrr/common/teleop_setpoint.hpp"

namespace satyrr::robot::control {

struct ReferenceCommand {
  // velocity mode: forward_velocity_mps is the desired wheel velocity; acceleration mode:
  // tilt_des_rad is theta_R^des (forward positive) with its two derivatives; yaw rate in
  // both. arm_request is the supervisor's, not the controller's.
  TeleopSetpoint setpoint;
  // > 0: lowers the configured top speed (the safety supervisor's cap); 0: no extra cap.
  double speed_cap_mps = 0.0;
  // false: missing or stale command. The reference then never jumps: velocity mode holds
  // its target, acceleration mode ramps the tilt to 0 (holding the speed), yaw rate holds.
  bool valid = false;
};

// The reference state q_ref = [x_m, tilt_rad, xd_mps, tilt_rate_radps] plus feedforward.
struct Reference {
  double x_m = 0.0;
  double xd_mps = 0.0;
  double xdd_mps2 = 0.0;
  double tilt_rad = 0.0;                 // lean the model needs for xdd_mps2
  double tilt_rate_radps = 0.0;
  double tilt_accel_radps2 = 0.0;
  double yaw_rad = 0.0;
  double yaw_rate_radps = 0.0;
  double speed_cap_mps = 0.0;            // the cap in force this step
  bool speed_capped = false;             // xd_des held at the cap this step
};

}  // namespace satyrr::robot::control
