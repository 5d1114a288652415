#pragma once
// Operator reference (plain mirror of TeleopCommand after the safety supervisor) and the
// reference the balance controller tracks.
#include <cstdint>

namespace satyrr::robot::control {

enum class ReferenceMode : std::uint8_t { kStop, kVelocity, kAcceleration };

struct ReferenceCommand {
  ReferenceMode mode = ReferenceMode::kStop;
  double forward_velocity_mps = 0.0;     // velocity mode: desired wheel velocity
  double yaw_rate_radps = 0.0;           // both modes
  double tilt_des_rad = 0.0;             // acceleration mode: theta_R^des (forward positive)
  double tilt_des_rate_radps = 0.0;
  double tilt_des_accel_radps2 = 0.0;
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
