#pragma once
// Names of the wire's named values (RobotState's SAFETY_STATE_* and SAFETY_REASON_*
// constants, ros2/satyrr_v<major>_msgs), the same words on both sides of the link:
// robot_agent/safety's to_string(SafetyState / SafetyReason) gives these (a unit test checks).
// A value the message does not define is "UNKNOWN" (state) or "unknown" (reason).
#include <cstdint>
#include <satyrr_msgs/wire.hpp>
#include <string>

namespace satyrr::msg_names {

// RobotState.safety_state and .safety_reason (uint32 on the wire) by name.
const char* safety_state_name(std::uint32_t s) noexcept;
const char* safety_reason_name(std::uint32_t r) noexcept;

// RobotState.device_fault_flags (RobotState.msg's layout), decoded. The name of one bit
// (0..31), e.g. "IMU stale", "wheel_left no reply", "CAN bus-off", "IMU device fault";
// a reserved bit is "reserved bit N".
std::string device_fault_bit_name(unsigned bit);
// Every set bit's name, lowest bit first, joined by ", "; "none" for 0. Allocates: for
// status lines and summaries, never in a loop step.
std::string device_fault_names(std::uint32_t flags);

}  // namespace satyrr::msg_names
