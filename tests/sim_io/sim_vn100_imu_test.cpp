// Simulated VN-100 at the packet level (label unit): real packets through the real parser,
// the mounting round trip, chunked streams, garbage and corrupted packets.
#include "satyrr/robot_sim_io/sim_vn100_imu.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "satyrr/robot_io/vn100_imu_sample.hpp"

using namespace satyrr;
using robot_sim_io::SimImuStreamConfig;
using robot_sim_io::SimVn100Imu;

namespace {

// A source that has a new sample every `every` polls, with a known trajectory.
class ScriptedImu final : public robot::Imu {
 public:
  explicit ScriptedImu(int every = 1) : every_(every) {}
  robot::DeviceStatus poll(std::int64_t now, robot::ImuSample& s) noexcept override {
    if (polls_++ % every_ == 0) {
      held_.pitch_rad = 0.2 * std::sin(1e-9 * static_cast<double>(now));
      held_.pitch_rate_radps = 0.3 * std::cos(1e-9 * static_cast<double>(now));
      held_.yaw_rate_radps = -0.4;
      held_.roll_rad = 0.01;
      held_.sample_stamp_mono_ns = now;
      ++held_.sample_count;
      held_.valid = true;
    }
    s = held_;
    return robot::DeviceStatus::kOk;
  }
  robot::ImuSample held_{};

 private:
  int every_;
  int polls_ = 0;
};

robot_io::ImuConfig mounted_backwards() {
  robot_io::ImuConfig m;
  m.pitch_sign = -1.0;
  m.pitch_rate_axis = 0;
  m.pitch_rate_sign = -1.0;
  return m;
}

}  // namespace

TEST(SimVn100Imu,
     when_mounting_inverted_into_packets_expect_parser_path_returns_the_source_sample) {
  ScriptedImu source;
  SimImuStreamConfig stream;
  stream.max_chunks = 7;
  SimVn100Imu imu(source, mounted_backwards(), stream, 3);
  robot::ImuSample out{};
  for (int k = 0; k < 500; ++k) {
    const std::int64_t now = 1'000'000'000LL + k * 5'000'000LL;
    ASSERT_EQ(imu.poll(now, out), robot::DeviceStatus::kOk) << "poll " << k;
    EXPECT_NEAR(out.pitch_rad, source.held_.pitch_rad, 1e-6);
    EXPECT_NEAR(out.pitch_rate_radps, source.held_.pitch_rate_radps, 1e-6);
    EXPECT_NEAR(out.yaw_rate_radps, -0.4, 1e-6);
    EXPECT_NEAR(out.roll_rad, 0.01, 1e-6);
    EXPECT_EQ(out.sample_stamp_mono_ns, now) << "stamped at the read, as the serial backend does";
  }
  EXPECT_EQ(out.sample_count, 500U);
  EXPECT_EQ(imu.parser_stats().packets, 500U);
  EXPECT_GT(imu.stream_stats().chunks, 1000U) << "packets really arrived in pieces";
}

TEST(SimVn100Imu, when_source_has_no_new_sample_expect_no_packet_and_status_ages) {
  ScriptedImu source(4);  // 200 Hz source, 800 Hz polls
  SimVn100Imu imu(source, robot_io::ImuConfig{}, SimImuStreamConfig{}, 1);
  robot::ImuSample out{};
  for (int k = 0; k < 40; ++k) imu.poll(k * 1'250'000LL, out);
  EXPECT_EQ(imu.stream_stats().packets_encoded, 10U);
  EXPECT_EQ(out.sample_count, 10U);
  // Source stops: after fault_after_s the parsed path reports kFault like the serial backend.
  robot::ImuSample frozen = out;
  EXPECT_EQ(
      robot_io::imu_status(frozen, out.sample_stamp_mono_ns + 200'000'000, robot_io::ImuConfig{}),
      robot::DeviceStatus::kFault);
}

TEST(
    SimVn100Imu,
    when_packets_corrupted_and_garbage_injected_expect_crc_failures_counted_and_samples_delivered) {
  ScriptedImu source;
  SimImuStreamConfig stream;
  stream.max_chunks = 5;
  stream.corrupt_probability = 0.1;
  stream.garbage_probability = 0.2;
  stream.garbage_max_bytes = 40;
  SimVn100Imu imu(source, robot_io::ImuConfig{}, stream, 11);
  robot::ImuSample out{};
  for (int k = 0; k < 5000; ++k) imu.poll(k * 5'000'000LL, out);
  const auto& st = imu.stream_stats();
  const auto& ps = imu.parser_stats();
  EXPECT_NEAR(static_cast<double>(st.packets_corrupted), 500.0, 80.0);
  EXPECT_GT(st.garbage_bytes, 10000U);
  EXPECT_GE(ps.crc_failures, st.packets_corrupted) << "every flipped bit is a CRC failure";
  // Every intact packet gets through (a phantom header in garbage may hold the last one back).
  EXPECT_GE(st.samples_delivered + 1, st.packets_encoded - st.packets_corrupted);
  EXPECT_LE(st.samples_delivered, st.packets_encoded - st.packets_corrupted);
  EXPECT_EQ(out.sample_count, st.samples_delivered);
  EXPECT_GT(ps.skipped_bytes, 0U);
  std::printf(
      "stream: %llu packets, %llu corrupted, %llu garbage bytes -> %llu samples, %llu CRC "
      "failures, "
      "%llu bad headers\n",
      static_cast<unsigned long long>(st.packets_encoded),
      static_cast<unsigned long long>(st.packets_corrupted),
      static_cast<unsigned long long>(st.garbage_bytes),
      static_cast<unsigned long long>(st.samples_delivered),
      static_cast<unsigned long long>(ps.crc_failures),
      static_cast<unsigned long long>(ps.bad_headers));
}
