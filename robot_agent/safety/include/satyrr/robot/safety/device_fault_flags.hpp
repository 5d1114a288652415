#pragma once
// RobotState.device_fault_flags as the robot composes it today (idl/RobotState.idl
// DEVICE_FAULT_*; src/safety_wire.cpp static_asserts the values; the stop issue changes
// this layout, whose parts overlap): SafetyOutput::fault_flags (bits 0..7 silent motors, then
// kFaultImuStale..kFaultFallen in safety_io.hpp), OR motor i's fault code
// << (kFaultMotorCodeBits * i), OR the CAN bus fault bits << kFaultBusShift.
#include <array>
#include <cstddef>
#include <cstdint>

namespace satyrr::robot::safety {

inline constexpr std::uint32_t kFaultMotorSilentMask = 0xFFu;  // bit i: motor i silent
inline constexpr std::uint32_t kFaultMotorCodeBits = 4;
inline constexpr std::uint32_t kFaultBusShift = 16;

template <std::size_t N>
constexpr std::uint32_t device_fault_flags(std::uint32_t supervisor_flags, const std::array<std::uint32_t, N>& motor_faults,
                                           std::uint32_t bus_faults) noexcept {
  std::uint32_t flags = supervisor_flags;
  for (std::size_t i = 0; i < N; ++i) flags |= motor_faults[i] << (kFaultMotorCodeBits * i);
  return flags | bus_faults << kFaultBusShift;
}

}  // namespace satyrr::robot::safety
