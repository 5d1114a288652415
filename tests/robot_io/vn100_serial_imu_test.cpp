// The VN-100 serial backend end to end over a pseudo-terminal pair: the test writes real
// binary packets into the master side, the backend reads the slave side.
#include "satyrr/robot_io/vn100_serial_imu.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <termios.h>
#include <unistd.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

using namespace satyrr::robot_io;
using satyrr::robot::DeviceStatus;
using satyrr::robot::ImuSample;

namespace {

struct Pty {
  int master = -1;
  std::string slave;
  Pty() {
    master = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master >= 0 && ::grantpt(master) == 0 && ::unlockpt(master) == 0) slave = ::ptsname(master);
  }
  ~Pty() {
    if (master >= 0) ::close(master);
  }
  void write_bytes(const std::uint8_t* p, std::size_t n) const {
    ASSERT_EQ(::write(master, p, n), static_cast<ssize_t>(n));
  }
};

std::vector<std::uint8_t> packet(float pitch_deg, float rate_y, std::uint64_t time_startup_ns = 0) {
  Vn100Packet p;
  p.fields = kVn100TimeStartup | kVn100YawPitchRoll | kVn100AngularRate;
  p.time_startup_ns = time_startup_ns;
  p.yaw_pitch_roll_deg = {0.0f, pitch_deg, 1.0f};
  p.angular_rate_radps = {0.0f, rate_y, 0.5f};
  std::vector<std::uint8_t> b(kVn100MaxPacketBytes);
  b.resize(encode_vn100_packet(p, b.data(), b.size()));
  return b;
}

// poll until the sample count reaches `count` (bytes through a pty arrive promptly; bounded).
bool poll_until(Vn100SerialImu& imu, ImuSample& s, std::uint64_t count, std::int64_t now) {
  for (int i = 0; i < 2000 && s.sample_count < count; ++i) {
    imu.poll(now, s);
    ::usleep(500);
  }
  return s.sample_count >= count;
}

ImuConfig config(const std::string& port) {
  ImuConfig c;
  c.port = port;
  c.baud = 921600;
  c.pitch_sign = -1.0;  // mounted backwards
  return c;
}

}  // namespace

TEST(Vn100SerialImu, when_opened_expect_raw_8n1_at_configured_baud) {
  Pty pty;
  ASSERT_FALSE(pty.slave.empty());
  Vn100SerialImu imu(config(pty.slave));
  const int probe =
      ::open(pty.slave.c_str(), O_RDWR | O_NOCTTY);  // sees the settings the backend left
  ASSERT_GE(probe, 0);
  termios t{};
  ASSERT_EQ(::tcgetattr(probe, &t), 0);
  ::close(probe);
  EXPECT_EQ(t.c_cflag & CSIZE, static_cast<tcflag_t>(CS8));
  EXPECT_EQ(t.c_cflag & (PARENB | CSTOPB | CRTSCTS), 0U);
  EXPECT_EQ(t.c_lflag & (ICANON | ECHO | ISIG), 0U);
  EXPECT_EQ(t.c_iflag & (IXON | ICRNL), 0U);
  EXPECT_EQ(t.c_oflag & OPOST, 0U);
  EXPECT_EQ(cfgetispeed(&t), static_cast<speed_t>(B921600));
  EXPECT_EQ(cfgetospeed(&t), static_cast<speed_t>(B921600));
  EXPECT_EQ(t.c_cc[VMIN], 0);
}

TEST(Vn100SerialImu, when_port_missing_expect_error_naming_it) {
  try {
    Vn100SerialImu imu(config("/dev/does-not-exist-ttyUSB9"));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/does-not-exist-ttyUSB9"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("No such file"), std::string::npos) << e.what();
  }
}

TEST(Vn100SerialImu, when_packet_arrives_in_partial_reads_expect_one_mapped_sample) {
  Pty pty;
  Vn100SerialImu imu(config(pty.slave));
  ImuSample s;
  EXPECT_EQ(imu.poll(1'000, s), DeviceStatus::kFault) << "no sample yet";
  const auto b = packet(10.0f, 0.75f);
  // first half, a poll in between (partial read), then the rest
  pty.write_bytes(b.data(), 15);
  ::usleep(2000);
  imu.poll(2'000, s);
  EXPECT_EQ(s.sample_count, 0U);
  pty.write_bytes(b.data() + 15, b.size() - 15);
  ASSERT_TRUE(poll_until(imu, s, 1, 3'000));
  EXPECT_NEAR(s.pitch_rad, -10.0 * std::numbers::pi / 180.0, 1e-6);
  EXPECT_NEAR(s.pitch_rate_radps, 0.75, 1e-6);
  EXPECT_EQ(s.sample_stamp_mono_ns, 3'000);
  EXPECT_EQ(imu.poll(3'000, s), DeviceStatus::kOk);
}

TEST(Vn100SerialImu, when_writer_stalls_expect_degraded_then_fault_then_recovery) {
  Pty pty;
  ImuConfig c = config(pty.slave);
  Vn100SerialImu imu(c);
  ImuSample s;
  const auto b = packet(2.0f, 0.1f);
  pty.write_bytes(b.data(), b.size());
  ASSERT_TRUE(poll_until(imu, s, 1, 0));
  // the writer stalls mid-packet: nothing new, the sample ages. The stalled packet holds a
  // sample the sensor took 1 ms before the writer resumes (sensor clock = host clock here).
  const auto next = packet(3.0f, 0.2f, 209'000'000);
  pty.write_bytes(next.data(), 20);
  EXPECT_EQ(imu.poll(10'000'000, s), DeviceStatus::kOk);
  EXPECT_EQ(imu.poll(50'000'000, s), DeviceStatus::kDegraded);
  EXPECT_EQ(imu.poll(200'000'000, s), DeviceStatus::kFault);
  EXPECT_EQ(s.sample_count, 1U);
  // it resumes: the stalled packet completes and is used
  pty.write_bytes(next.data() + 20, next.size() - 20);
  ASSERT_TRUE(poll_until(imu, s, 2, 210'000'000));
  EXPECT_NEAR(s.pitch_rad, -3.0 * std::numbers::pi / 180.0, 1e-6);
  EXPECT_EQ(imu.poll(210'000'000, s), DeviceStatus::kOk);
  EXPECT_EQ(imu.parser_stats().crc_failures, 0U);
}

TEST(Vn100SerialImu,
     when_sensor_sends_crc_valid_nan_packets_expect_no_sample_then_degraded_then_fault) {
  Pty pty;
  Vn100SerialImu imu(config(pty.slave));
  ImuSample s;
  const auto good = packet(2.0f, 0.1f, 5'000'000);
  pty.write_bytes(good.data(), good.size());
  ASSERT_TRUE(poll_until(imu, s, 1, 0));
  // The sensor keeps talking, but every packet holds a NaN pitch: it is parsed (the CRC is
  // good) and refused, so the sample ages exactly as if the sensor had gone quiet.
  std::uint64_t t_ns = 5'000'000;
  for (std::int64_t now : {10'000'000LL, 50'000'000LL, 200'000'000LL}) {
    const auto nan = packet(std::numeric_limits<float>::quiet_NaN(), 0.1f, t_ns += 5'000'000);
    pty.write_bytes(nan.data(), nan.size());
    ::usleep(3000);
    const DeviceStatus st = imu.poll(now, s);
    EXPECT_EQ(st, now < 20'000'000    ? DeviceStatus::kOk
                  : now < 100'000'000 ? DeviceStatus::kDegraded
                                      : DeviceStatus::kFault)
        << now;
  }
  EXPECT_EQ(s.sample_count, 1U);
  EXPECT_TRUE(std::isfinite(s.pitch_rad));
  EXPECT_EQ(imu.parser_stats().crc_failures, 0U);
  EXPECT_EQ(imu.parser_stats().packets, 4U);
  EXPECT_EQ(imu.sample_check_stats().non_finite, 3U);
  // Good packets again: recovered. Sensor clock = host clock + 5 ms (the first packet was
  // read at 0), so a sample taken at 210 ms host time carries 215 ms.
  const auto again = packet(2.0f, 0.1f, 215'000'000);
  pty.write_bytes(again.data(), again.size());
  ASSERT_TRUE(poll_until(imu, s, 2, 210'000'000));
  EXPECT_EQ(imu.poll(210'000'000, s), DeviceStatus::kOk);
}

TEST(Vn100SerialImu,
     when_reads_stall_and_a_burst_of_old_packets_arrives_expect_the_sample_age_from_time_startup) {
  Pty pty;
  Vn100SerialImu imu(config(pty.slave));
  ImuSample s;
  // Sensor clock = host clock - 1 s; every packet read 0.5 ms after its sample, 200 Hz.
  const std::int64_t to_host = 1'000'000'000;
  std::uint64_t t = 3'000'000'000;
  std::uint64_t count = 0;
  for (int k = 0; k < 20; ++k, t += 5'000'000) {
    const auto b = packet(1.0f, 0.1f, t);
    pty.write_bytes(b.data(), b.size());
    ASSERT_TRUE(poll_until(imu, s, ++count, static_cast<std::int64_t>(t) + to_host + 500'000));
  }
  // The host stops reading for a while; 8 packets pile up and are read 30 ms after the newest.
  for (int k = 0; k < 8; ++k, t += 5'000'000) {
    const auto b = packet(2.0f, 0.1f, t);
    pty.write_bytes(b.data(), b.size());
  }
  const std::uint64_t newest = t - 5'000'000;
  const std::int64_t read_ns = static_cast<std::int64_t>(newest) + to_host + 30'000'000;
  ASSERT_TRUE(poll_until(imu, s, count + 8, read_ns));
  EXPECT_EQ(s.sample_stamp_mono_ns, static_cast<std::int64_t>(newest) + to_host + 500'000)
      << "stamped when it was measured (plus the usual delay), not when it was read";
  EXPECT_EQ(imu.poll(read_ns, s), DeviceStatus::kDegraded) << "29.5 ms old: beyond stale_after_s";
}
