// VN-100 packets that pass the CRC but carry values no sensor can measure, or a clock that
// stands still: real binary packets (encode_vn100_packet, CRC checked) through the real
// parser into accept_vn100_packet, the mapping every VN-100 backend uses.
#include "satyrr/robot_io/vn100_sample_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "satyrr/robot_io/crc16_xmodem.hpp"
#include "satyrr/robot_io/vn100_imu_sample.hpp"
#include "satyrr/robot_io/vn100_parser.hpp"

using namespace satyrr::robot_io;
using satyrr::robot::ImuSample;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

Vn100Packet good_packet(std::uint64_t t_ns) {
  Vn100Packet p;
  p.fields = kVn100TimeStartup | kVn100YawPitchRoll | kVn100AngularRate | kVn100Accel;
  p.time_startup_ns = t_ns;
  p.yaw_pitch_roll_deg = {10.0f, 3.0f, -1.0f};
  p.angular_rate_radps = {0.1f, 0.2f, -0.3f};
  p.accel_mps2 = {0.5f, 0.0f, -9.81f};
  return p;
}

// Encodes `p` (the CRC is valid), parses the bytes and hands the parsed packet to
// accept_vn100_packet, as a backend does.
struct Rig {
  ImuConfig config;
  Vn100Parser parser;
  Vn100SampleCheck check{config};
  SensorClockMap clock{config.time_offset_window_s};
  ImuSample latest;
  std::uint64_t parsed = 0;

  explicit Rig(ImuConfig c = ImuConfig{}) : config(c), check(c), clock(c.time_offset_window_s) {}
  bool feed(const Vn100Packet& p, std::int64_t stamp_ns = 1) {
    std::vector<std::uint8_t> b(kVn100MaxPacketBytes);
    b.resize(encode_vn100_packet(p, b.data(), b.size()));
    EXPECT_FALSE(b.empty());
    EXPECT_EQ(crc16_xmodem(b.data() + 1, b.size() - 1), 0) << "the packet's CRC is valid";
    bool accepted = false;
    parser.feed(b.data(), b.size(), [&](const Vn100Packet& q) {
      ++parsed;
      accepted = accept_vn100_packet(q, config, stamp_ns, check, clock, latest);
    });
    return accepted;
  }
};

}  // namespace

TEST(Vn100SampleCheck, when_accel_field_present_expect_it_round_trips_through_the_parser) {
  Vn100Parser parser;
  const Vn100Packet p = good_packet(5);
  std::vector<std::uint8_t> b(kVn100MaxPacketBytes);
  b.resize(encode_vn100_packet(p, b.data(), b.size()));
  ASSERT_EQ(b.size(), 4U + 8 + 12 + 12 + 12 + 2);
  Vn100Packet out;
  parser.feed(b.data(), b.size(), [&](const Vn100Packet& q) { out = q; });
  EXPECT_EQ(out.fields, p.fields);
  EXPECT_FLOAT_EQ(out.accel_mps2[2], -9.81f);
}

TEST(Vn100SampleCheck,
     when_a_crc_valid_packet_carries_nan_or_inf_expect_refused_and_last_sample_kept) {
  Rig r;
  ASSERT_TRUE(r.feed(good_packet(1'000'000), 100));
  const ImuSample before = r.latest;
  std::vector<Vn100Packet> bad(5, good_packet(0));
  bad[0].yaw_pitch_roll_deg[1] = kNaN;  // pitch: would blind the fall check
  bad[1].angular_rate_radps[1] = kNaN;
  bad[2].yaw_pitch_roll_deg[0] = kInf;  // yaw: unused by the controller, still a broken sensor
  bad[3].accel_mps2[2] = -kInf;
  bad[4].angular_rate_radps[2] = -kNaN;
  for (std::size_t i = 0; i < bad.size(); ++i) {
    SCOPED_TRACE(i);
    bad[i].time_startup_ns = 2'000'000 + i * 5'000'000;
    EXPECT_FALSE(r.feed(bad[i], 200 + static_cast<std::int64_t>(i)));
    EXPECT_EQ(r.latest.sample_count, before.sample_count);
    EXPECT_EQ(r.latest.sample_stamp_mono_ns, 100) << "the previous sample ages on";
    EXPECT_TRUE(std::isfinite(r.latest.pitch_rad));
  }
  EXPECT_EQ(r.parsed, 6U) << "every packet passed the CRC and was parsed";
  EXPECT_EQ(r.check.stats().non_finite, 5U);
  // The next good packet is used again: one bad packet costs one sample.
  EXPECT_TRUE(r.feed(good_packet(40'000'000), 300));
  EXPECT_EQ(r.latest.sample_stamp_mono_ns, 300);
  EXPECT_EQ(r.check.stats().accepted, 2U);
}

TEST(Vn100SampleCheck, when_values_exceed_the_configured_physical_bounds_expect_refused) {
  ImuConfig c;
  c.max_angle_rad = 1.0;  // 57.3 deg
  c.max_rate_radps = 10.0;
  c.max_accel_mps2 = 50.0;
  Rig r(c);
  std::uint64_t t = 0;
  auto packet = [&] { return good_packet(t += 5'000'000); };
  Vn100Packet p = packet();
  p.yaw_pitch_roll_deg[1] = 57.0f;
  EXPECT_TRUE(r.feed(p)) << "inside the bounds";
  p = packet();
  p.yaw_pitch_roll_deg[1] = 58.0f;
  EXPECT_FALSE(r.feed(p)) << "pitch beyond max_angle_rad";
  p = packet();
  p.yaw_pitch_roll_deg[2] = -58.0f;
  EXPECT_FALSE(r.feed(p)) << "roll beyond max_angle_rad";
  p = packet();
  p.angular_rate_radps[0] = -10.5f;
  EXPECT_FALSE(r.feed(p)) << "rate beyond max_rate_radps";
  p = packet();
  p.accel_mps2[1] = 51.0f;
  EXPECT_FALSE(r.feed(p)) << "acceleration beyond max_accel_mps2";
  p = packet();
  p.angular_rate_radps[1] = 1e30f;
  EXPECT_FALSE(r.feed(p)) << "a huge but finite float";
  EXPECT_EQ(r.check.stats().out_of_range, 5U);
  EXPECT_EQ(r.check.stats().accepted, 1U);
  // Defaults: |angle| <= pi, |rate| <= 35 rad/s, |accel| <= 160 m/s^2.
  Rig d;
  Vn100Packet q = good_packet(1);
  q.yaw_pitch_roll_deg[0] = 181.0f;
  EXPECT_FALSE(d.feed(q));
  q = good_packet(2);
  q.angular_rate_radps[2] = 36.0f;
  EXPECT_FALSE(d.feed(q));
  q = good_packet(3);
  q.yaw_pitch_roll_deg = {179.0f, 89.0f, -179.0f};
  q.angular_rate_radps = {34.0f, -34.0f, 34.0f};
  q.accel_mps2 = {150.0f, -150.0f, 150.0f};
  EXPECT_TRUE(d.feed(q));
}

TEST(Vn100SampleCheck,
     when_time_startup_stops_advancing_for_n_samples_expect_refused_until_it_advances) {
  ImuConfig c;
  c.frozen_time_after_samples = 3;
  Rig r(c);
  std::vector<bool> accepted;
  const std::uint64_t frozen = 50'000'000;
  ASSERT_TRUE(r.feed(good_packet(frozen - 5'000'000)));
  // The clock stands still for 6 packets (values still changing, CRC valid).
  for (int k = 0; k < 7; ++k) {
    Vn100Packet p = good_packet(frozen);
    p.yaw_pitch_roll_deg[1] = static_cast<float>(k);
    accepted.push_back(r.feed(p));
  }
  // Packets 0 (advanced), 1 and 2 (1 and 2 non-advancing in a row) are used; from the
  // third non-advancing one on they are refused.
  const std::vector<bool> expected{true, true, true, false, false, false, false};
  EXPECT_EQ(accepted, expected);
  EXPECT_EQ(r.check.stats().frozen_time, 4U);
  EXPECT_FLOAT_EQ(static_cast<float>(r.latest.pitch_rad * 180.0 / 3.14159265358979), 2.0f);
  // A clock that goes backwards does not advance either.
  EXPECT_FALSE(r.feed(good_packet(frozen - 1)));
  // It advances again: used at once.
  EXPECT_TRUE(r.feed(good_packet(frozen + 5'000'000)));
  EXPECT_TRUE(r.feed(good_packet(frozen + 10'000'000)));
}

TEST(Vn100SampleCheck, when_packets_carry_no_time_startup_expect_no_frozen_check) {
  ImuConfig c;
  c.frozen_time_after_samples = 1;
  Rig r(c);
  for (int k = 0; k < 5; ++k) {
    Vn100Packet p = good_packet(0);
    p.fields = kVn100YawPitchRoll | kVn100AngularRate;
    EXPECT_TRUE(r.feed(p)) << k;
  }
}
