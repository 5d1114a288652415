#include "satyrr/robot/safety/device_health.hpp"

namespace satyrr::robot::safety {

HealthVerdict DeviceHealth::update(const DeviceInput& d, bool fallen, std::int64_t now_ns,
                                   const SafetyConfig& cfg) noexcept {
  HealthVerdict v;  // the silent motors' own bits are their no-reply codes (device_fault_flags.hpp)
  const bool imu_stale = !(d.imu_age_s <= cfg.imu_stale_s);  // NaN counts as stale
  const bool torque_held =
      torque_saturated_.held_longer_than(d.torque_saturated, now_ns, cfg.torque_limit_hold_s);
  const bool speed_held =
      speed_saturated_.held_longer_than(d.speed_saturated, now_ns, cfg.speed_limit_hold_s);
  if (imu_stale) v.flags |= kFaultImuStale;
  if (d.can_bus_off) v.flags |= kFaultCanBusOff;
  if (torque_held) v.flags |= kFaultTorqueLimitHeld;
  if (speed_held) v.flags |= kFaultSpeedLimitHeld;
  if (fallen) v.flags |= kFaultFallen;
  // Most specific cause first: a bus-off silences every motor.
  if (d.can_bus_off)
    v.fault = SafetyReason::kCanBusOff;
  else if (d.motor_silent_mask != 0)
    v.fault = SafetyReason::kMotorSilent;
  else if (imu_stale)
    v.fault = SafetyReason::kImuStale;
  else if (torque_held)
    v.fault = SafetyReason::kTorqueLimitHeld;
  else if (speed_held)
    v.fault = SafetyReason::kSpeedLimitHeld;
  return v;
}

}  // namespace satyrr::robot::safety
