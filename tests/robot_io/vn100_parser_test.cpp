#include "satyrr/robot_io/vn100_parser.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "satyrr/robot_io/crc16_xmodem.hpp"

using namespace satyrr::robot_io;

namespace {

std::vector<std::uint8_t> packet_bytes(float pitch_deg, float rate_y, std::uint64_t t_ns,
                                       std::uint16_t fields = kVn100TimeStartup |
                                                              kVn100YawPitchRoll |
                                                              kVn100AngularRate) {
  Vn100Packet p;
  p.fields = fields;
  p.time_startup_ns = t_ns;
  p.yaw_pitch_roll_deg = {10.0f, pitch_deg, -2.0f};
  p.angular_rate_radps = {0.1f, rate_y, -0.3f};
  std::vector<std::uint8_t> out(kVn100MaxPacketBytes);
  out.resize(encode_vn100_packet(p, out.data(), out.size()));
  return out;
}

struct Collector {
  std::vector<Vn100Packet> packets;
  Vn100Parser parser;
  void feed(const std::vector<std::uint8_t>& b) {
    parser.feed(b.data(), b.size(), [this](const Vn100Packet& p) { packets.push_back(p); });
  }
};

}  // namespace

TEST(Crc16Xmodem, when_check_string_expect_standard_check_value) {
  const char* s = "123456789";
  EXPECT_EQ(crc16_xmodem(reinterpret_cast<const std::uint8_t*>(s), 9), 0x31C3);
}

TEST(Vn100Packet, when_encoded_expect_header_layout_and_crc_over_all_but_sync) {
  const auto b = packet_bytes(1.5f, 0.25f, 42);
  // 4 header bytes + 8 (time) + 12 (ypr) + 12 (rate) + 2 crc.
  ASSERT_EQ(b.size(), 38U);
  EXPECT_EQ(b[0], 0xFA);
  EXPECT_EQ(b[1], 0x01);
  EXPECT_EQ(b[2], 0x29);  // bits 0, 3, 5
  EXPECT_EQ(b[3], 0x00);
  EXPECT_EQ(b[4], 42);  // time startup, little-endian
  EXPECT_EQ(crc16_xmodem(b.data() + 1, b.size() - 1), 0);
}

TEST(Vn100Parser, when_packets_split_in_one_byte_reads_expect_all_decoded) {
  Collector c;
  for (int i = 0; i < 5; ++i) {
    for (std::uint8_t byte :
         packet_bytes(static_cast<float>(i), 0.5f, static_cast<std::uint64_t>(i) * 5'000'000)) {
      c.feed({byte});
    }
  }
  ASSERT_EQ(c.packets.size(), 5U);
  EXPECT_FLOAT_EQ(c.packets[3].yaw_pitch_roll_deg[1], 3.0f);
  EXPECT_FLOAT_EQ(c.packets[3].angular_rate_radps[1], 0.5f);
  EXPECT_EQ(c.packets[4].time_startup_ns, 20'000'000U);
  EXPECT_EQ(c.parser.stats().crc_failures, 0U);
}

TEST(Vn100Parser, when_crc_corrupted_expect_counted_and_dropped) {
  Collector c;
  auto bad = packet_bytes(7.0f, 0.0f, 1);
  bad[10] ^= 0x40;  // flip one payload bit
  c.feed(packet_bytes(1.0f, 0.0f, 0));
  c.feed(bad);
  c.feed(packet_bytes(2.0f, 0.0f, 2));
  ASSERT_EQ(c.packets.size(), 2U);
  EXPECT_FLOAT_EQ(c.packets[0].yaw_pitch_roll_deg[1], 1.0f);
  EXPECT_FLOAT_EQ(c.packets[1].yaw_pitch_roll_deg[1], 2.0f);
  EXPECT_EQ(c.parser.stats().crc_failures, 1U);
}

TEST(Vn100Parser, when_packet_truncated_expect_resync_on_next_packet) {
  Collector c;
  auto cut = packet_bytes(9.0f, 0.0f, 1);
  cut.resize(17);  // sync, header and part of the payload, then the line drops out
  c.feed(cut);
  c.feed(packet_bytes(3.0f, 0.0f, 2));
  c.feed(packet_bytes(4.0f, 0.0f, 3));
  ASSERT_EQ(c.packets.size(), 2U);
  EXPECT_FLOAT_EQ(c.packets[0].yaw_pitch_roll_deg[1], 3.0f);
  EXPECT_FLOAT_EQ(c.packets[1].yaw_pitch_roll_deg[1], 4.0f);
  EXPECT_GE(c.parser.stats().crc_failures, 1U);
}

TEST(Vn100Parser, when_garbage_and_unknown_groups_precede_packet_expect_packet_found) {
  Collector c;
  c.feed({0x00, 0x13, 0xFA, 0x02, 0x00, 0x00, 0xFA, 0x01, 0x00, 0x80, 0x55});
  c.feed(packet_bytes(5.0f, 0.0f, 0));
  ASSERT_EQ(c.packets.size(), 1U);
  EXPECT_FLOAT_EQ(c.packets[0].yaw_pitch_roll_deg[1], 5.0f);
  EXPECT_EQ(c.parser.stats().bad_headers, 2U);
  EXPECT_GE(c.parser.stats().skipped_bytes, 3U);
}

TEST(Vn100Parser,
     when_two_million_random_bytes_interleaved_with_packets_expect_no_crash_and_recovery) {
  Collector c;
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> chunk(1, 300);
  std::vector<std::uint8_t> buf;
  std::size_t random_bytes = 0;
  int good = 0;
  while (random_bytes < 2'000'000) {
    buf.resize(static_cast<std::size_t>(chunk(rng)));
    for (auto& b : buf) b = static_cast<std::uint8_t>(byte(rng));
    // sprinkle sync bytes and plausible headers so the header/CRC paths get exercised
    if (buf.size() > 4 && (random_bytes / 300) % 3 == 0) {
      buf[0] = 0xFA;
      buf[1] = 0x01;
    }
    random_bytes += buf.size();
    c.feed(buf);
    if ((random_bytes / 1000) % 50 == 0) {
      c.feed(packet_bytes(1.0f, 2.0f, 3));
      ++good;
    }
  }
  const std::size_t before = c.packets.size();
  c.feed(std::vector<std::uint8_t>(kVn100MaxPacketBytes, 0x00));  // flush any half-packet
  c.feed(packet_bytes(6.0f, 0.0f, 0));
  ASSERT_GT(c.packets.size(), before);
  EXPECT_FLOAT_EQ(c.packets.back().yaw_pitch_roll_deg[1], 6.0f);
  EXPECT_GT(c.parser.stats().crc_failures + c.parser.stats().bad_headers, 1000U);
  // Most injected packets survive (one can be swallowed when a random header before it
  // claims a longer payload that covers it).
  EXPECT_GT(static_cast<int>(c.packets.size()), good / 2);
}
