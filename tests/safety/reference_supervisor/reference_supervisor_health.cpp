// FROZEN REFERENCE (tests only), see reference_supervisor.hpp.
// SafetySupervisor: device faults and link quality (degrade and recover thresholds).
#include <cmath>

#include "reference_supervisor_detail.hpp"
#include "satyrr/robot/safety/device_fault_flags.hpp"

namespace satyrr::robot::safety_reference {
using namespace supervisor_detail;

SafetyReason SafetySupervisor::device_fault(const SafetyInput& in, std::uint32_t& flags) noexcept {
  const DeviceInput& d = in.devices;
  const std::int64_t now = in.now_mono_ns;
  flags = 0;  // the silent motors' own bits are their no-reply codes (device_fault_flags.hpp)
  const bool imu_stale = !(d.imu_age_s <= cfg_.imu_stale_s);  // NaN counts as stale
  // Held strictly longer than the configured time.
  if (d.torque_saturated && torque_sat_since_ns_ < 0) torque_sat_since_ns_ = now;
  if (!d.torque_saturated) torque_sat_since_ns_ = -1;
  if (d.speed_saturated && speed_sat_since_ns_ < 0) speed_sat_since_ns_ = now;
  if (!d.speed_saturated) speed_sat_since_ns_ = -1;
  const bool torque_held =
      torque_sat_since_ns_ >= 0 && elapsed_s(now, torque_sat_since_ns_) > cfg_.torque_limit_hold_s;
  const bool speed_held =
      speed_sat_since_ns_ >= 0 && elapsed_s(now, speed_sat_since_ns_) > cfg_.speed_limit_hold_s;
  if (imu_stale) flags |= kFaultImuStale;
  if (d.can_bus_off) flags |= kFaultCanBusOff;
  if (torque_held) flags |= kFaultTorqueLimitHeld;
  if (speed_held) flags |= kFaultSpeedLimitHeld;
  if (in.controller.fallen) flags |= kFaultFallen;
  // Most specific cause first: a bus-off silences every motor.
  if (d.can_bus_off) return SafetyReason::kCanBusOff;
  if (d.motor_silent_mask != 0) return SafetyReason::kMotorSilent;
  if (imu_stale) return SafetyReason::kImuStale;
  if (torque_held) return SafetyReason::kTorqueLimitHeld;
  if (speed_held) return SafetyReason::kSpeedLimitHeld;
  return SafetyReason::kNone;
}

// The window p99 must stay above its threshold for degrade_latency_hold_s: one stall (a
// burst of late samples) lifts the window's p99 for at most the window's length, a link
// whose latency has really grown keeps it up. Timed in every state, so arming on a link
// that has been slow for the hold goes to DEGRADED directly.
void SafetySupervisor::update_latency(const SafetyInput& in) noexcept {
  const LinkInput& l = in.link;
  const bool high = l.latency_valid && std::isfinite(l.latency_p99_ms) &&
                    l.latency_p99_ms > cfg_.degrade_latency_p99_ms;
  latency_high_held_ =
      held_for(high, in.now_mono_ns, latency_high_since_ns_, cfg_.degrade_latency_hold_s);
}

bool SafetySupervisor::link_bad(const LinkInput& l, SafetyReason& why) const noexcept {
  if (l.loss_valid && std::isfinite(l.loss_percent_window) &&
      l.loss_percent_window > cfg_.degrade_loss_percent) {
    why = SafetyReason::kLinkLossHigh;
    return true;
  }
  if (latency_high_held_) {
    why = SafetyReason::kLatencyHigh;
    return true;
  }
  return false;
}

// Recovery needs positive evidence on loss (always measurable on the robot); latency
// must be below its threshold when it is measured at all.
bool SafetySupervisor::link_good(const LinkInput& l) const noexcept {
  const bool loss_ok = l.loss_valid && l.loss_percent_window < cfg_.recover_loss_percent;
  const bool lat_measured = l.latency_valid && std::isfinite(l.latency_p99_ms);
  return loss_ok && (!lat_measured || l.latency_p99_ms < cfg_.recover_latency_p99_ms);
}
}  // namespace satyrr::robot::safety_reference
