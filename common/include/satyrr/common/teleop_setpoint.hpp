#pragma once
// The operator's set-point as it travels from the HMI's mapping (HmiPipeline output) to the
// robot's ReferenceGenerator input. One type and one mode enum on both sides; each agent
// converts it to and from the IDL (TeleopCommand) exactly once, at its DDS edge.
#include <cstdint>

namespace satyrr {

// Values equal the IDL's CommandMode (static_asserts at the DDS edges tie them together).
enum class TeleopMode : std::uint8_t { kStop = 0, kVelocity = 1, kAcceleration = 2 };

struct TeleopSetpoint {
  TeleopMode mode = TeleopMode::kStop;
  double forward_velocity_mps = 0.0;  // velocity mapping: desired forward velocity
  double yaw_rate_radps = 0.0;        // both mappings
  double tilt_des_rad = 0.0;          // acceleration mapping: theta_R^des (forward positive)
  double tilt_des_rate_radps = 0.0;
  double tilt_des_accel_radps2 = 0.0;
  bool arm_request = false;  // the operator holds "arm" (acts on a rising edge)
};

// The set-point with every motion term zeroed (mode kStop), keeping the arm request.
constexpr TeleopSetpoint stopped(TeleopSetpoint s) noexcept {
  return TeleopSetpoint{TeleopMode::kStop, 0.0, 0.0, 0.0, 0.0, 0.0, s.arm_request};
}

}  // namespace satyrr
