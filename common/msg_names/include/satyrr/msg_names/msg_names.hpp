#pragma once
// Names of the wire enums' values (idl/Common.idl), the same words on both sides of the link:
// robot_agent/safety's to_string(SafetyState / SafetyReason) gives these (a unit test checks).
// A value the IDL does not define is "UNKNOWN" (state) or "unknown" (reason).
#include <satyrr_msgs/Common.h>
#include <satyrr_msgs/wire.hpp>

#include <cstdint>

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

}  // namespace satyrr::msg_names
