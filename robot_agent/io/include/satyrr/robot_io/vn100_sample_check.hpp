#pragma once
// Plausibility of a CRC-checked VN-100 packet before it becomes the robot's IMU sample. The
// CRC only proves that the bytes arrived as sent: a sensor (or firmware) fault can send a
// NaN, an absurd value or a clock that stands still with a valid CRC. A packet is refused
// when it carries
//   - a non-finite float in YawPitchRoll, AngularRate or Accel;
//   - |yaw|, |pitch| or |roll| > max_angle_rad, an angular rate component beyond
//     max_rate_radps, or an acceleration component beyond max_accel_mps2 (ImuConfig);
//   - a TimeStartup that has not advanced for frozen_time_after_samples packets in a row
//     (each compared with the packet before it; refused until the clock advances again).
// A refused packet is not a sample: `latest` keeps the previous one and ages, so a sensor
// that keeps sending bad packets is reported through the same path as one that stops
// sending: imu_status() degrades after stale_after_s and faults after fault_after_s, and
// the safety supervisor faults with "IMU stale" once the sample is older than imu_stale_s
// (RobotCore passes the estimator's sample age). One refused packet among good ones costs
// one sample. Pure, no allocation.
#include <cstdint>

#include "satyrr/robot_io/robot_io_config.hpp"
#include "satyrr/robot_io/vn100_packet.hpp"

namespace satyrr::robot_io {

enum class Vn100Verdict : std::uint8_t { kAccepted, kNonFinite, kOutOfRange, kFrozenTime };

struct Vn100SampleCheckStats {
  std::uint64_t accepted = 0;
  std::uint64_t non_finite = 0;
  std::uint64_t out_of_range = 0;
  std::uint64_t frozen_time = 0;
};

class Vn100SampleCheck {
 public:
  explicit Vn100SampleCheck(const ImuConfig& config) noexcept : config_(config) {}
  // Judges one packet (and counts it); call once per parsed packet, in arrival order.
  Vn100Verdict check(const Vn100Packet& p) noexcept;
  const Vn100SampleCheckStats& stats() const noexcept { return stats_; }

 private:
  Vn100Verdict judge(const Vn100Packet& p) noexcept;

  ImuConfig config_;
  bool have_time_ = false;
  std::uint64_t last_time_ns_ = 0;
  int frozen_run_ = 0;  // consecutive packets whose TimeStartup did not advance
  Vn100SampleCheckStats stats_;
};

const char* to_string(Vn100Verdict v) noexcept;

}  // namespace satyrr::robot_io
