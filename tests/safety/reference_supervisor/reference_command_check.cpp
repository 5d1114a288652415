// FROZEN REFERENCE (tests only), see reference_supervisor.hpp.
#include <cmath>

#include "reference_supervisor_detail.hpp"

namespace satyrr::robot::safety_reference {

SafetyReason check_command_values(const CommandInput& in, const CommandLimits& l) noexcept {
  const TeleopSetpoint& c = in.setpoint;
  const double v[5] = {c.forward_velocity_mps, c.yaw_rate_radps, c.tilt_des_rad,
                       c.tilt_des_rate_radps, c.tilt_des_accel_radps2};
  const double lim[5] = {l.forward_velocity_mps, l.yaw_rate_radps, l.tilt_rad, l.tilt_rate_radps,
                         l.tilt_accel_radps2};
  for (double x : v)
    if (!std::isfinite(x)) return SafetyReason::kCommandNonFinite;
  for (int i = 0; i < 5; ++i)
    if (std::fabs(v[i]) > lim[i]) return SafetyReason::kCommandOutOfRange;
  return SafetyReason::kNone;
}

bool command_near_zero(const CommandInput& in, const ArmConfig& a) noexcept {
  const TeleopSetpoint& c = in.setpoint;
  switch (c.mode) {
    case TeleopMode::kStop:
      return true;
    case TeleopMode::kVelocity:
      return std::fabs(c.forward_velocity_mps) < a.max_forward_velocity_mps &&
             std::fabs(c.yaw_rate_radps) < a.max_yaw_rate_radps;
    case TeleopMode::kAcceleration:
      return std::fabs(c.tilt_des_rad) < a.max_tilt_rad &&
             std::fabs(c.tilt_des_rate_radps) < a.max_tilt_rate_radps &&
             std::fabs(c.yaw_rate_radps) < a.max_yaw_rate_radps;
  }
  return false;
}

}  // namespace satyrr::robot::safety_reference
