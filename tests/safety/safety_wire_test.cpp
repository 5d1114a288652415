// The robot supervisor's names and fault-flag layout as the HMI reads them from the wire
// (satyrr::msg_names over idl/; the values themselves are tied by static_asserts in
// robot_agent/safety/src/safety_wire.cpp).
#include <gtest/gtest.h>

#include <array>
#include <cstdint>

#include "satyrr/msg_names/msg_names.hpp"
#include "satyrr/robot/safety/device_fault_flags.hpp"
#include "satyrr/robot/safety/safety_io.hpp"
#include "satyrr/robot/safety/safety_state.hpp"

namespace satyrr::robot::safety {
namespace {

TEST(SafetyWire, every_state_and_reason_prints_as_the_hmi_names_it_from_the_wire) {
  for (std::uint32_t s = 0; s <= static_cast<std::uint32_t>(SafetyState::kEstopped); ++s) {
    EXPECT_STREQ(to_string(static_cast<SafetyState>(s)), msg_names::safety_state_name(s)) << "state " << s;
  }
  for (std::uint32_t r = 0; r <= static_cast<std::uint32_t>(SafetyReason::kNoCompatibleHmi); ++r) {
    EXPECT_STREQ(to_string(static_cast<SafetyReason>(r)), msg_names::safety_reason_name(r)) << "reason " << r;
  }
  EXPECT_STREQ(msg_names::safety_reason_name(29), "no compatible HMI");  // the newest, appended
  EXPECT_STREQ(msg_names::safety_state_name(99), "UNKNOWN");
  EXPECT_STREQ(msg_names::safety_reason_name(999), "unknown");
}

TEST(SafetyWire, device_fault_flags_or_the_supervisor_flags_the_motor_codes_by_4_bits_and_the_bus_faults_by_16) {
  const std::array<std::uint32_t, 4> motors{0x1u, 0x0u, 0x4u, 0x2u};
  const std::uint32_t supervisor = kFaultImuStale | 0x02u;  // IMU stale, motor 1 silent
  const std::uint32_t expected = supervisor | 0x1u | (0x4u << 8) | (0x2u << 12) | (0x5u << 16);
  EXPECT_EQ(device_fault_flags(supervisor, motors, 0x5u), expected);
  EXPECT_EQ(device_fault_flags(kFaultFallen, std::array<std::uint32_t, 4>{}, 0u), kFaultFallen);
}

}  // namespace
}  // namespace satyrr::robot::safety
