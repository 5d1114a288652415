#pragma once
// RobotState.device_fault_flags, one layout without overlaps
// (ros2/satyrr_v2_msgs/msg/RobotState.msg DEVICE_FAULT_*; src/safety_wire.cpp static_asserts the
// values):
//   bits  0..7   SafetyOutput::fault_flags (kFaultImuStale..kFaultFallen, safety_io.hpp)
//   bits  8..23  motor i's fault code (robot::MotorFault, 4 bits) << (8 + 4 i)
//   bits 24..27  the CAN bus fault bits (robot::BusFault)
//   bits 28..31  the IMU device's poll status (degraded, fault)
// satyrr::msg_names::device_fault_names decodes it.
#include <array>
#include <cstddef>
#include <cstdint>

namespace satyrr::robot::safety {

inline constexpr std::uint32_t kFaultMotorShift = 8;
inline constexpr std::uint32_t kFaultMotorCodeBits = 4;
inline constexpr std::uint32_t kFaultMotorCodeMask = (1u << kFaultMotorCodeBits) - 1u;
inline constexpr std::uint32_t kFaultBusShift = 24;
inline constexpr std::uint32_t kFaultBusMask = 0xFu;
inline constexpr std::uint32_t kFaultImuShift = 28;
inline constexpr std::uint32_t kFaultImuDeviceDegraded = 1u << 0;  // << kFaultImuShift
inline constexpr std::uint32_t kFaultImuDeviceFault = 1u << 1;

// The position of motor i's code bit `code` (a robot::MotorFault bit).
constexpr std::uint32_t motor_fault_bit(std::size_t motor, std::uint32_t code) noexcept {
  return (code & kFaultMotorCodeMask)
         << (kFaultMotorShift + kFaultMotorCodeBits * static_cast<std::uint32_t>(motor));
}

// Parts wider than their field are cut to it (never spill into a neighbour); at most 4 motors.
template <std::size_t N>
constexpr std::uint32_t device_fault_flags(std::uint32_t supervisor_flags,
                                           const std::array<std::uint32_t, N>& motor_faults,
                                           std::uint32_t bus_faults,
                                           std::uint32_t imu_device_bits = 0) noexcept {
  static_assert(N <= 4, "four motor nibbles in bits 8..23");
  std::uint32_t flags = supervisor_flags & 0xFFu;
  for (std::size_t i = 0; i < N; ++i) flags |= motor_fault_bit(i, motor_faults[i]);
  return flags | (bus_faults & kFaultBusMask) << kFaultBusShift |
         (imu_device_bits & 0xFu) << kFaultImuShift;
}

}  // namespace satyrr::robot::safety
