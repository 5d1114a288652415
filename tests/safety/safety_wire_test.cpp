// The robot supervisor's names and fault-flag layout as the HMI reads them from the wire
// (satyrr::msg_names over idl/; the values themselves are tied by static_asserts in
// robot_agent/safety/src/safety_wire.cpp).
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "satyrr/msg_names/msg_names.hpp"
#include "satyrr/robot/motor_set.hpp"
#include "satyrr/robot/safety/device_fault_flags.hpp"
#include "satyrr/robot/safety/safety_io.hpp"
#include "satyrr/robot/safety/safety_state.hpp"

namespace satyrr::robot::safety {
namespace {

TEST(SafetyWire, every_state_and_reason_prints_as_the_hmi_names_it_from_the_wire) {
  for (std::uint32_t s = 0; s <= static_cast<std::uint32_t>(SafetyState::kEstopped); ++s) {
    EXPECT_STREQ(to_string(static_cast<SafetyState>(s)), msg_names::safety_state_name(s))
        << "state " << s;
  }
  for (std::uint32_t r = 0; r <= static_cast<std::uint32_t>(SafetyReason::kNotEnabled); ++r) {
    EXPECT_STREQ(to_string(static_cast<SafetyReason>(r)), msg_names::safety_reason_name(r))
        << "reason " << r;
  }
  EXPECT_STREQ(msg_names::safety_reason_name(29), "no compatible HMI");  // the newest, appended
  EXPECT_STREQ(msg_names::safety_state_name(99), "UNKNOWN");
  EXPECT_STREQ(msg_names::safety_reason_name(999), "unknown");
}

// One layout, no overlaps: every input bit of every part lands on exactly one bit of
// RobotState.device_fault_flags, no two inputs share one, and the HMI's decode names it as
// itself only (the motor by name, the code by name).
TEST(SafetyWire,
     each_fault_bit_raised_alone_appears_as_itself_only_in_the_flags_and_the_hmi_decode) {
  struct Input {
    std::uint32_t supervisor = 0;
    std::array<std::uint32_t, 4> motors{};
    std::uint32_t bus = 0;
    std::uint32_t imu = 0;
    std::string name;
  };
  std::vector<Input> inputs;
  const std::pair<std::uint32_t, const char*> supervisor[] = {
      {kFaultImuStale, "IMU stale"},
      {kFaultCanBusOff, "CAN bus-off (supervisor)"},
      {kFaultTorqueLimitHeld, "torque limit held"},
      {kFaultSpeedLimitHeld, "speed limit held"},
      {kFaultFallen, "fallen"}};
  for (const auto& [bit, name] : supervisor) inputs.push_back({bit, {}, 0, 0, name});
  const char* motor_names[] = {"hip_left", "hip_right", "wheel_left", "wheel_right"};
  const std::pair<std::uint32_t, const char*> codes[] = {{kMotorFaultNoReply, "no reply"},
                                                         {kMotorFaultNotEnabled, "not enabled"},
                                                         {kMotorFaultBadReply, "bad reply"}};
  for (std::size_t m = 0; m < 4; ++m) {
    for (const auto& [code, name] : codes) {
      Input in;
      in.motors[m] = code;
      in.name = std::string(motor_names[m]) + " " + name;
      inputs.push_back(in);
    }
  }
  const std::pair<std::uint32_t, const char*> bus[] = {{kBusFaultErrorPassive, "CAN error passive"},
                                                       {kBusFaultBusOff, "CAN bus-off"},
                                                       {kBusFaultTxFailed, "CAN tx failed"}};
  for (const auto& [bit, name] : bus) inputs.push_back({0, {}, bit, 0, name});
  inputs.push_back({0, {}, 0, kFaultImuDeviceDegraded, "IMU device degraded"});
  inputs.push_back({0, {}, 0, kFaultImuDeviceFault, "IMU device fault"});

  std::uint32_t seen = 0;
  for (const Input& in : inputs) {
    const std::uint32_t flags = device_fault_flags(in.supervisor, in.motors, in.bus, in.imu);
    EXPECT_EQ(std::popcount(flags), 1) << in.name << ": 0x" << std::hex << flags;
    EXPECT_EQ(flags & seen, 0u) << in.name << " overlaps another part";
    seen |= flags;
    EXPECT_EQ(msg_names::device_fault_names(flags), in.name);
  }
  EXPECT_EQ(device_fault_flags(kFaultFallen, std::array<std::uint32_t, 4>{}, 0u), kFaultFallen);
  EXPECT_EQ(msg_names::device_fault_names(0), "none");
  // A part wider than its field is cut to it, never spilling into the neighbour's bits.
  EXPECT_EQ(device_fault_flags(0x100u, std::array<std::uint32_t, 4>{0x10u, 0, 0, 0}, 0x10u, 0x10u),
            0u);
  EXPECT_EQ(msg_names::device_fault_names(kFaultImuStale | motor_fault_bit(3, kMotorFaultNoReply)),
            "IMU stale, wheel_right no reply");
}

}  // namespace
}  // namespace satyrr::robot::safety
