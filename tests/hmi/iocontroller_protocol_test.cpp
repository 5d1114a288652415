#include "satyrr/hmi_io/iocontroller_protocol.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

using namespace satyrr::hmi_io;

namespace {
std::string hexify(std::span<const std::uint8_t> b) {
  std::string s;
  char buf[4];
  for (std::size_t i = 0; i < b.size(); ++i) {
    std::snprintf(buf, sizeof buf, i ? " %02x" : "%02x", b[i]);
    s += buf;
  }
  return s;
}
// Hand-worked (IOCONTROLLER_PROTOCOL.md, "Worked example"): seq 1, stamp 1e9 ns = 0x3B9ACA00,
// cells 1.0 0.5 -1.0 2.0 0.25 0.0 V, lengths 0.5 0.75 m, status cells+actuators ok.
const char* kSensorGolden =
    "53 48 49 4f 01 01 01 03 01 00 00 00 00 ca 9a 3b 00 00 00 00 00 00 00 00 "
    "00 00 80 3f 00 00 00 3f 00 00 80 bf 00 00 00 40 00 00 80 3e 00 00 00 00 "
    "00 00 00 3f 00 00 40 3f 5a 2d 3e 8a";
// seq 7, stamp 2e9 ns = 0x77359400, echo 1, forces -12.5 N (0xC1480000), 100 N (0x42C80000), drives
// on.
const char* kCommandGolden =
    "53 48 49 4f 01 02 01 00 07 00 00 00 00 94 35 77 00 00 00 00 01 00 00 00 "
    "00 00 48 c1 00 00 c8 42 52 f4 52 78";

SensorFrame golden_sensor() {
  SensorFrame f;
  f.status = kStatusCellsOk | kStatusActuatorsOk;
  f.seq = 1;
  f.sample_stamp_ns = 1'000'000'000;
  f.load_cell = {1.0f, 0.5f, -1.0f, 2.0f, 0.25f, 0.0f};
  f.actuator_length_m = {0.5f, 0.75f};
  return f;
}
}  // namespace

TEST(IoControllerProtocol, crc32_is_the_ieee_check_value) {
  const std::string s = "123456789";
  EXPECT_EQ(crc32_ieee({reinterpret_cast<const std::uint8_t*>(s.data()), s.size()}), 0xCBF43926u);
}

TEST(IoControllerProtocol, sensor_frame_matches_hand_worked_bytes_and_round_trips) {
  std::array<std::uint8_t, kSensorFrameSize> b;
  encode_sensor(golden_sensor(), b);
  EXPECT_EQ(hexify(b), kSensorGolden);
  SensorFrame d;
  ASSERT_EQ(decode_sensor(b, d), DecodeStatus::kOk);
  EXPECT_EQ(d.seq, 1u);
  EXPECT_EQ(d.sample_stamp_ns, 1'000'000'000);
  EXPECT_EQ(d.load_cell[2], -1.0f);
  EXPECT_EQ(d.actuator_length_m[1], 0.75f);
}

TEST(IoControllerProtocol, command_frame_matches_hand_worked_bytes_and_round_trips) {
  CommandFrame c;
  c.flags = kCommandEnableDrives;
  c.seq = 7;
  c.send_stamp_ns = 2'000'000'000;
  c.echo_sensor_seq = 1;
  c.force_n = {-12.5f, 100.0f};
  std::array<std::uint8_t, kCommandFrameSize> b;
  encode_command(c, b);
  EXPECT_EQ(hexify(b), kCommandGolden);
  CommandFrame d;
  ASSERT_EQ(decode_command(b, d), DecodeStatus::kOk);
  EXPECT_EQ(d.force_n[0], -12.5f);
  EXPECT_EQ(d.echo_sensor_seq, 1u);
}

TEST(IoControllerProtocol, corrupted_truncated_foreign_and_future_datagrams_are_refused) {
  std::array<std::uint8_t, kSensorFrameSize> b;
  encode_sensor(golden_sensor(), b);
  SensorFrame d;
  for (std::size_t i = 0; i < b.size(); ++i) {
    auto c = b;
    c[i] ^= 0x10;
    EXPECT_NE(decode_sensor(c, d), DecodeStatus::kOk) << "bit flip in byte " << i << " accepted";
  }
  EXPECT_EQ(decode_sensor(std::span<const std::uint8_t>(b.data(), 59), d),
            DecodeStatus::kWrongSize);
  auto v2 = b;
  v2[4] = 2;
  EXPECT_EQ(decode_sensor(v2, d), DecodeStatus::kBadVersion);
  auto flip = b;
  flip[20] ^= 1;
  EXPECT_EQ(decode_sensor(flip, d), DecodeStatus::kBadCrc);
  std::array<std::uint8_t, kCommandFrameSize> cmd{};
  encode_command(CommandFrame{}, cmd);
  EXPECT_EQ(decode_sensor(cmd, d), DecodeStatus::kWrongSize);
  CommandFrame cf;
  std::array<std::uint8_t, kCommandFrameSize> wrong_type = cmd;
  wrong_type[5] = kTypeSensor;
  EXPECT_EQ(decode_command(wrong_type, cf), DecodeStatus::kBadType);
}
