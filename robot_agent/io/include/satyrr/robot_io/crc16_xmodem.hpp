#pragma once
// CRC-16/XMODEM (poly 0x1021, init 0x0000, no reflection, no final xor), as used by the
// VN-100 binary protocol over everything after the 0xFA sync byte. Running the CRC over a
// whole packet including its big-endian CRC field gives 0. Check value: "123456789" -> 0x31C3.
#include <cstddef>
#include <cstdint>

namespace satyrr::robot_io {

inline std::uint16_t crc16_xmodem(const std::uint8_t* data, std::size_t n, std::uint16_t crc = 0) {
  for (std::size_t i = 0; i < n; ++i) {
    crc = static_cast<std::uint16_t>(crc ^ (std::uint16_t{data[i]} << 8));
    for (int b = 0; b < 8; ++b) {
      crc = (crc & 0x8000U) ? static_cast<std::uint16_t>((crc << 1) ^ 0x1021U)
                            : static_cast<std::uint16_t>(crc << 1);
    }
  }
  return crc;
}

}  // namespace satyrr::robot_io
