#pragma once
// One classic CAN frame as it travels through every bus backend (SocketCAN, in-process
// virtual bus, test fakes). Plain struct, no kernel headers: the codec and the motor
// manager stay pure.
#include <array>
#include <cstdint>

namespace satyrr::robot_io {

struct CanFrame {
  std::uint32_t id = 0;  // 11-bit standard identifier
  std::uint8_t dlc = 0;  // 0..8 data bytes
  std::array<std::uint8_t, 8> data{};
  // Reception stamp on CLOCK_MONOTONIC (kernel timestamp converted, or the virtual bus's
  // delivery time); 0 for frames being sent.
  std::int64_t stamp_mono_ns = 0;
};

inline bool operator==(const CanFrame& a, const CanFrame& b) {
  if (a.id != b.id || a.dlc != b.dlc) return false;
  for (std::size_t i = 0; i < a.dlc && i < a.data.size(); ++i) {
    if (a.data[i] != b.data[i]) return false;
  }
  return true;
}

}  // namespace satyrr::robot_io
