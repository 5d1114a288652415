#pragma once
// A simulated VN-100 at the protocol level. Each new sample of the source IMU (the
// SimulatedRobot's SimImu: 200 Hz, noise, sample and hold) becomes a real binary packet
//   Common group: TimeStartup (sample stamp), YawPitchRoll (deg), AngularRate (rad/s)
// written with the mounting inverted (VN pitch = pitch_sign * pitch, angular rate[axis] =
// pitch_rate_sign * pitch rate, z = yaw rate), encoded by encode_vn100_packet, optionally
// preceded by garbage, corrupted (one bit flipped after the header) and split into random
// chunks, and fed through Vn100Parser. The parsed packets reach `latest` through
// accept_vn100_packet, the code Vn100SerialImu uses (with its sample check: a source sample
// holding NaN or a frozen stamp becomes a packet the check refuses), stamped as the serial
// backend stamps them: TimeStartup (the source sample's stamp) mapped to the host clock by
// a SensorClockMap over the poll times; status by imu_status. poll() does not allocate or throw.
#include <array>
#include <cstdint>
#include <random>

#include "satyrr/robot/imu.hpp"
#include "satyrr/robot_io/robot_io_config.hpp"
#include "satyrr/robot_io/sensor_clock_map.hpp"
#include "satyrr/robot_io/vn100_parser.hpp"
#include "satyrr/robot_io/vn100_sample_check.hpp"
#include "satyrr/robot_sim_io/sim_bus_config.hpp"

namespace satyrr::robot_sim_io {

struct SimImuStreamStats {
  std::uint64_t packets_encoded = 0;
  std::uint64_t packets_corrupted = 0;
  std::uint64_t garbage_bytes = 0;
  std::uint64_t chunks = 0;
  std::uint64_t samples_delivered = 0;  // parsed packets accepted into `latest`
};

// Inverse of the mounting in accept_vn100_packet: the packet a VN-100 mounted as `m` sends
// for `sample` (exposed for tests).
robot_io::Vn100Packet vn100_packet_for(const robot::ImuSample& sample,
                                       const robot_io::ImuConfig& m);

class SimVn100Imu final : public robot::Imu {
 public:
  // `source` must outlive this object. `seed` drives chunking, garbage and corruption.
  SimVn100Imu(robot::Imu& source, const robot_io::ImuConfig& mounting,
              const SimImuStreamConfig& stream, std::uint64_t seed);
  robot::DeviceStatus poll(std::int64_t now_mono_ns, robot::ImuSample& latest) noexcept override;

  const robot_io::Vn100ParserStats& parser_stats() const { return parser_.stats(); }
  const robot_io::Vn100SampleCheckStats& sample_check_stats() const { return check_.stats(); }
  const SimImuStreamStats& stream_stats() const { return stats_; }

 private:
  std::size_t build_stream(const robot::ImuSample& s) noexcept;  // bytes in bytes_
  int uniform_int(int lo, int hi) noexcept;                      // [lo, hi]

  robot::Imu& source_;
  robot_io::ImuConfig mounting_;
  SimImuStreamConfig stream_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  robot_io::Vn100Parser parser_;
  robot_io::Vn100SampleCheck check_;
  robot_io::SensorClockMap clock_;
  robot::ImuSample source_sample_{};
  std::uint64_t last_source_count_ = 0;
  std::array<std::uint8_t, robot_io::kVn100MaxPacketBytes + 64> bytes_{};
  SimImuStreamStats stats_;
};

}  // namespace satyrr::robot_sim_io
