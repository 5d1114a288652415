#include "satyrr/robot_io/vn100_parser.hpp"

#include "satyrr/robot_io/crc16_xmodem.hpp"

namespace satyrr::robot_io {

bool decode_vn100_payload(std::uint16_t mask, const std::uint8_t* payload, std::size_t n,
                          Vn100Packet& out) {
  if (vn100_common_payload_size(mask) != n || n == 0) return false;
  out = Vn100Packet{};
  out.fields = mask;
  const std::uint8_t* p = payload;
  for (int bit = 0; bit < 15; ++bit) {
    if (!(mask & (1U << bit))) continue;
    if (bit == 0) std::memcpy(&out.time_startup_ns, p, 8);
    if (bit == 3) std::memcpy(out.yaw_pitch_roll_deg.data(), p, 12);
    if (bit == 5) std::memcpy(out.angular_rate_radps.data(), p, 12);
    if (bit == 8) std::memcpy(out.accel_mps2.data(), p, 12);
    p += vn100_common_field_size(bit);
  }
  return true;
}

void Vn100Parser::drop(std::size_t count) {
  if (count >= length_) {
    length_ = 0;
    return;
  }
  std::memmove(buffer_.data(), buffer_.data() + count, length_ - count);
  length_ -= count;
}

bool Vn100Parser::extract(Vn100Packet& out) {
  for (;;) {
    std::size_t skip = 0;
    while (skip < length_ && buffer_[skip] != kVn100Sync) ++skip;
    stats_.skipped_bytes += skip;
    drop(skip);
    if (length_ < 4) return false;
    const std::uint16_t mask = static_cast<std::uint16_t>(buffer_[2] | (buffer_[3] << 8));
    const std::size_t payload = vn100_common_payload_size(mask);
    if (buffer_[1] != kVn100GroupCommon || payload == 0) {
      ++stats_.bad_headers;
      drop(1);
      continue;
    }
    const std::size_t total = 4 + payload + 2;
    if (length_ < total) return false;
    if (crc16_xmodem(buffer_.data() + 1, total - 1) != 0) {
      ++stats_.crc_failures;
      drop(1);
      continue;
    }
    decode_vn100_payload(mask, buffer_.data() + 4, payload, out);
    ++stats_.packets;
    drop(total);
    return true;
  }
}

}  // namespace satyrr::robot_io
