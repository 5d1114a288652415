// The VN-100 sample age from the sensor's own time: SensorClockMap alone, and through the
// parser into accept_vn100_packet and imu_status as a backend uses them. The sensor samples
// at 200 Hz on its own clock (TimeStartup); the host reads the packets some delay later.
#include "satyrr/robot_io/sensor_clock_map.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <vector>

#include "satyrr/robot_io/vn100_imu_sample.hpp"
#include "satyrr/robot_io/vn100_parser.hpp"

using namespace satyrr::robot_io;
using satyrr::robot::DeviceStatus;
using satyrr::robot::ImuSample;

namespace {

constexpr std::int64_t kPeriodNs = 5'000'000;            // 200 Hz
constexpr std::int64_t kSensorToHostNs = 7'000'000'000;  // host time = sensor time + this
constexpr std::int64_t kDelayNs = 500'000;               // the usual transport delay

Vn100Packet packet(std::uint64_t t_ns, float pitch_deg = 1.0f) {
  Vn100Packet p;
  p.fields = kVn100TimeStartup | kVn100YawPitchRoll | kVn100AngularRate;
  p.time_startup_ns = t_ns;
  p.yaw_pitch_roll_deg = {0.0f, pitch_deg, 0.0f};
  p.angular_rate_radps = {0.0f, 0.1f, 0.0f};
  return p;
}

// Packets as bytes through the parser into accept_vn100_packet, read at `read_ns`.
struct Rig {
  ImuConfig config;
  Vn100Parser parser;
  Vn100SampleCheck check{config};
  SensorClockMap clock{config.time_offset_window_s};
  ImuSample latest;

  void read(const std::vector<Vn100Packet>& packets, std::int64_t read_ns) {
    std::vector<std::uint8_t> bytes;
    for (const auto& p : packets) {
      std::vector<std::uint8_t> b(kVn100MaxPacketBytes);
      b.resize(encode_vn100_packet(p, b.data(), b.size()));
      bytes.insert(bytes.end(), b.begin(), b.end());
    }
    parser.feed(bytes.data(), bytes.size(), [&](const Vn100Packet& q) {
      accept_vn100_packet(q, config, read_ns, check, clock, latest);
    });
  }
};

std::uint64_t sensor_time(int k) {
  return static_cast<std::uint64_t>(1'000'000'000 + k * kPeriodNs);
}
std::int64_t host_time(int k) {
  return static_cast<std::int64_t>(sensor_time(k)) + kSensorToHostNs;
}

}  // namespace

TEST(SensorClockMap,
     when_reads_come_with_varying_delay_expect_samples_placed_at_most_the_minimum_delay_late) {
  SensorClockMap map(2.0);
  std::mt19937 rng(3);
  std::uniform_int_distribution<std::int64_t> delay(300'000, 1'500'000);
  std::int64_t worst_late = 0;
  for (int k = 0; k < 1000; ++k) {
    const std::int64_t read = host_time(k) + delay(rng);
    const std::int64_t stamp = map.to_host_ns(sensor_time(k), read);
    EXPECT_LE(stamp, read) << "never after its own read";
    if (k < 100) continue;  // the window's first 0.5 s: its minimum may still be a late one
    worst_late = std::max(worst_late, stamp - host_time(k));
    EXPECT_GE(stamp, host_time(k)) << "never before it was measured";
  }
  // ~350 reads per window with delays uniform in 0.3 .. 1.5 ms: the window's minimum lies
  // within a few tens of us of 0.3 ms.
  EXPECT_LE(worst_late, 360'000) << "the minimum delay (300 us) and a little";
  EXPECT_GE(worst_late, 300'000);
  EXPECT_EQ(map.restarts(), 0U);
}

TEST(SensorClockMap,
     when_serial_read_stalls_then_a_burst_of_old_samples_arrives_expect_their_true_old_age) {
  Rig r;
  // 1 s of normal reads, each packet 0.5 ms after its sample.
  int k = 0;
  for (; k < 200; ++k) r.read({packet(sensor_time(k))}, host_time(k) + kDelayNs);
  ASSERT_EQ(imu_status(r.latest, host_time(k - 1) + kDelayNs, r.config), DeviceStatus::kOk);
  // The read stalls: samples k .. k+11 (55 ms) stay in the pipe and arrive in one burst
  // 40 ms after the newest of them was measured.
  std::vector<Vn100Packet> burst;
  for (int j = 0; j < 12; ++j)
    burst.push_back(packet(sensor_time(k + j), 2.0f + static_cast<float>(j)));
  const int newest = k + 11;
  const std::int64_t read_ns = host_time(newest) + 40'000'000;
  r.read(burst, read_ns);
  EXPECT_EQ(r.latest.sample_count, 212U);
  const double age_s = static_cast<double>(read_ns - r.latest.sample_stamp_mono_ns) * 1e-9;
  EXPECT_NEAR(age_s, 0.040 - 0.0005, 1e-6)
      << "the newest sample of the burst is 40 ms old, not fresh";
  EXPECT_EQ(r.latest.sample_stamp_mono_ns, host_time(newest) + kDelayNs);
  EXPECT_EQ(imu_status(r.latest, read_ns, r.config), DeviceStatus::kDegraded)
      << "older than stale_after_s (20 ms)";
  // Read-time stamping would have called it fresh: age 0 at its read.
  std::printf(
      "burst after a stalled read: newest sample %.1f ms old at its read (read-time stamp: 0 ms)\n",
      age_s * 1e3);
  // Normal reads again: fresh samples.
  r.read({packet(sensor_time(newest + 1))}, host_time(newest + 1) + kDelayNs);
  EXPECT_EQ(imu_status(r.latest, host_time(newest + 1) + kDelayNs, r.config), DeviceStatus::kOk);
}

TEST(SensorClockMap,
     when_the_first_reads_are_delayed_expect_the_offset_to_drop_to_the_undelayed_one) {
  SensorClockMap map(2.0);
  map.to_host_ns(sensor_time(0), host_time(0) + 30'000'000);  // a stale buffer at start-up
  EXPECT_EQ(map.offset_ns(), kSensorToHostNs + 30'000'000);
  map.to_host_ns(sensor_time(1), host_time(1) + kDelayNs);
  EXPECT_EQ(map.offset_ns(), kSensorToHostNs + kDelayNs);
}

TEST(SensorClockMap, when_the_sensor_restarts_expect_the_offset_estimated_anew) {
  SensorClockMap map(2.0);
  for (int k = 0; k < 100; ++k) map.to_host_ns(sensor_time(k), host_time(k) + kDelayNs);
  // Power cycle: TimeStartup starts again near zero, 0.3 s later in host time.
  const std::int64_t reboot_host = host_time(100) + 300'000'000;
  for (int k = 0; k < 10; ++k) {
    const auto t = static_cast<std::uint64_t>(k * kPeriodNs);
    const std::int64_t read = reboot_host + k * kPeriodNs + kDelayNs;
    EXPECT_EQ(map.to_host_ns(t, read), reboot_host + k * kPeriodNs + kDelayNs) << k;
  }
  EXPECT_EQ(map.restarts(), 1U);
}

TEST(SensorClockMap, when_the_sensor_clock_drifts_100_ppm_expect_the_window_to_follow_it) {
  // A sensor clock 100 ppm slow over 60 s: read - sensor grows by 6 ms, so an all-time
  // minimum would place the last samples 6 ms early; the 2 s window keeps the error within
  // 2 s x 100 ppm = 0.2 ms.
  SensorClockMap map(2.0);
  std::int64_t worst_ns = 0;
  for (int k = 0; k < 12000; ++k) {
    const std::int64_t host = host_time(0) + static_cast<std::int64_t>(k) * kPeriodNs;
    const auto sensor =
        static_cast<std::uint64_t>(1'000'000'000 + static_cast<double>(k) * kPeriodNs * 0.9999);
    const std::int64_t stamp = map.to_host_ns(sensor, host + kDelayNs);
    worst_ns = std::max(worst_ns, std::abs(stamp - (host + kDelayNs)));
  }
  EXPECT_LE(worst_ns, 200'000 + 1'000);
  EXPECT_GT(worst_ns, 100'000) << "the drift must show for this test to mean anything";
  EXPECT_EQ(map.restarts(), 0U);
}

TEST(SensorClockMap, when_a_packet_has_no_time_startup_expect_its_read_time) {
  Rig r;
  Vn100Packet p = packet(0);
  p.fields = kVn100YawPitchRoll | kVn100AngularRate;
  r.read({p}, 123'456'789);
  EXPECT_EQ(r.latest.sample_stamp_mono_ns, 123'456'789);
  EXPECT_FALSE(r.clock.started());
}
