#include "satyrr/robot_io/vn100_packet.hpp"

#include <cstring>

#include "satyrr/robot_io/crc16_xmodem.hpp"

namespace satyrr::robot_io {

namespace {
constexpr std::array<std::uint8_t, 15> kCommonSizes{8,  8,  8,  12, 16, 12, 24, 12,
                                                    12, 24, 20, 28, 2,  4,  8};

void put_le(std::uint8_t* p, const void* value, std::size_t n) {
  // x86-64 and ARM64 robot computers are little-endian, as is the VN-100 payload.
  std::memcpy(p, value, n);
}
}  // namespace

std::size_t vn100_common_field_size(int bit) {
  if (bit < 0 || bit >= static_cast<int>(kCommonSizes.size())) return 0;
  return kCommonSizes[static_cast<std::size_t>(bit)];
}

std::size_t vn100_common_payload_size(std::uint16_t mask) {
  if (mask == 0 || (mask & 0x8000U) != 0) return 0;
  std::size_t n = 0;
  for (int bit = 0; bit < 15; ++bit) {
    if (mask & (1U << bit)) n += vn100_common_field_size(bit);
  }
  return n;
}

std::size_t encode_vn100_packet(const Vn100Packet& packet, std::uint8_t* out,
                                std::size_t capacity) {
  const std::size_t payload = vn100_common_payload_size(packet.fields);
  const std::size_t total = 4 + payload + 2;
  if (payload == 0 || total > capacity) return 0;
  out[0] = kVn100Sync;
  out[1] = kVn100GroupCommon;
  out[2] = static_cast<std::uint8_t>(packet.fields & 0xFFU);
  out[3] = static_cast<std::uint8_t>(packet.fields >> 8);
  std::uint8_t* p = out + 4;
  for (int bit = 0; bit < 15; ++bit) {
    if (!(packet.fields & (1U << bit))) continue;
    const std::size_t size = vn100_common_field_size(bit);
    std::memset(p, 0, size);
    if (bit == 0) put_le(p, &packet.time_startup_ns, 8);
    if (bit == 3) put_le(p, packet.yaw_pitch_roll_deg.data(), 12);
    if (bit == 5) put_le(p, packet.angular_rate_radps.data(), 12);
    if (bit == 8) put_le(p, packet.accel_mps2.data(), 12);
    p += size;
  }
  const std::uint16_t crc = crc16_xmodem(out + 1, 3 + payload);
  p[0] = static_cast<std::uint8_t>(crc >> 8);
  p[1] = static_cast<std::uint8_t>(crc & 0xFFU);
  return total;
}

}  // namespace satyrr::robot_io
