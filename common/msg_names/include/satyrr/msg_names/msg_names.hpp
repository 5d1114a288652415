#pragma once
// Names of the wire enums' values (idl/Common.idl), the same words on both sides of the link:
// robot_agent/safety's to_string(SafetyState / SafetyReason) gives these (a unit test checks).
// A value the IDL does not define is "UNKNOWN" (state) or "unknown" (reason).
#include <satyrr_msgs/Common.h>

#include <cstdint>
#include <satyrr_msgs/wire.hpp>
#include <string>

namespace satyrr::msg_names {

const char* to_string(satyrr::wire::SafetyState s) noexcept;
const char* to_string(satyrr::wire::SafetyReason r) noexcept;

// RobotState carries the reason as a uint32 (and the state is read back as one).
inline const char* safety_state_name(std::uint32_t s) noexcept {
  return to_string(static_cast<satyrr::wire::SafetyState>(s));
}
inline const char* safety_reason_name(std::uint32_t r) noexcept {
  return to_string(static_cast<satyrr::wire::SafetyReason>(r));
}

// RobotState.device_fault_flags (idl/RobotState.idl's layout), decoded. The name of one bit
// (0..31), e.g. "IMU stale", "wheel_left no reply", "CAN bus-off", "IMU device fault";
// a reserved bit is "reserved bit N".
std::string device_fault_bit_name(unsigned bit);
// Every set bit's name, lowest bit first, joined by ", "; "none" for 0. Allocates: for
// status lines and summaries, never in a loop step.
std::string device_fault_names(std::uint32_t flags);

}  // namespace satyrr::msg_names
