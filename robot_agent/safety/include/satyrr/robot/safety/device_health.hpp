#pragma once
// The devices' health as a verdict: the fault that takes the robot to FAULTED (priority: CAN
// bus-off > motor silent > IMU stale > torque limit held > speed limit held) and the
// supervisor's fault flags (SafetyOutput::fault_flags, bits 0..7). Saturations count once
// held strictly longer than their hold. Pure.
#include <cstdint>

#include "satyrr/robot/safety/hold_timer.hpp"
#include "satyrr/robot/safety/safety_config.hpp"
#include "satyrr/robot/safety/safety_io.hpp"

namespace satyrr::robot::safety {

struct HealthVerdict {
  SafetyReason fault = SafetyReason::kNone;  // kNone: no device fault
  std::uint32_t flags = 0;                   // kFault* bits
};

class DeviceHealth {
 public:
  HealthVerdict update(const DeviceInput& d, bool fallen, std::int64_t now_ns,
                       const SafetyConfig& cfg) noexcept;

 private:
  HoldTimer torque_saturated_;
  HoldTimer speed_saturated_;
};

}  // namespace satyrr::robot::safety
