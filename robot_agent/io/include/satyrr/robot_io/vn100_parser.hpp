#pragma once
// Streaming VN-100 binary parser. Bytes arrive in arbitrary chunks (serial reads); the
// parser keeps a fixed buffer, finds 0xFA, checks the header, waits for the whole packet
// and checks the CRC. A bad header or CRC drops only the sync byte and rescans, so a
// truncated packet followed by a good one loses only the truncated one.
// No allocation: the callback is a template parameter.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "satyrr/robot_io/vn100_packet.hpp"

namespace satyrr::robot_io {

struct Vn100ParserStats {
  std::uint64_t packets = 0;
  std::uint64_t crc_failures = 0;
  std::uint64_t bad_headers = 0;    // unsupported group or mask after a sync byte
  std::uint64_t skipped_bytes = 0;  // bytes discarded while looking for sync
};

class Vn100Parser {
 public:
  // Calls on_packet(const Vn100Packet&) for every valid packet in order.
  template <typename OnPacket>
  void feed(const std::uint8_t* data, std::size_t n, OnPacket&& on_packet) {
    while (n > 0) {
      const std::size_t room = buffer_.size() - length_;
      const std::size_t take = n < room ? n : room;
      std::memcpy(buffer_.data() + length_, data, take);
      length_ += take;
      data += take;
      n -= take;
      Vn100Packet packet;
      while (extract(packet)) on_packet(packet);
    }
  }
  const Vn100ParserStats& stats() const { return stats_; }

 private:
  // Returns true with `out` filled when one valid packet was consumed; false when more
  // bytes are needed.
  bool extract(Vn100Packet& out);
  void drop(std::size_t count);

  std::array<std::uint8_t, 2 * kVn100MaxPacketBytes> buffer_{};
  std::size_t length_ = 0;
  Vn100ParserStats stats_;
};

// Decodes the payload of a CRC-checked packet (exposed for tests).
bool decode_vn100_payload(std::uint16_t mask, const std::uint8_t* payload, std::size_t n,
                          Vn100Packet& out);

}  // namespace satyrr::robot_io
