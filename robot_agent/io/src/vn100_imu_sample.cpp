#include "satyrr/robot_io/vn100_imu_sample.hpp"

#include <numbers>

namespace satyrr::robot_io {

void to_imu_sample(const Vn100Packet& p, const ImuConfig& m, robot::ImuSample& out) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  out.pitch_rad = m.pitch_sign * static_cast<double>(p.yaw_pitch_roll_deg[1]) * kDeg;
  out.roll_rad = static_cast<double>(p.yaw_pitch_roll_deg[2]) * kDeg;
  out.pitch_rate_radps =
      m.pitch_rate_sign *
      static_cast<double>(p.angular_rate_radps[static_cast<std::size_t>(m.pitch_rate_axis)]);
  out.yaw_rate_radps = static_cast<double>(p.angular_rate_radps[2]);
  ++out.sample_count;
  out.valid = true;
}

bool accept_vn100_packet(const Vn100Packet& p, const ImuConfig& mounting, std::int64_t read_mono_ns,
                         Vn100SampleCheck& check, SensorClockMap& clock,
                         robot::ImuSample& latest) noexcept {
  constexpr std::uint16_t kNeeded = kVn100YawPitchRoll | kVn100AngularRate;
  if ((p.fields & kNeeded) != kNeeded) return false;
  if (check.check(p) != Vn100Verdict::kAccepted) return false;
  to_imu_sample(p, mounting, latest);
  latest.sample_stamp_mono_ns = (p.fields & kVn100TimeStartup) != 0
                                    ? clock.to_host_ns(p.time_startup_ns, read_mono_ns)
                                    : read_mono_ns;
  return true;
}

robot::DeviceStatus imu_status(const robot::ImuSample& s, std::int64_t now_mono_ns,
                               const ImuConfig& c) {
  if (!s.valid) return robot::DeviceStatus::kFault;
  const double age_s = static_cast<double>(now_mono_ns - s.sample_stamp_mono_ns) * 1e-9;
  if (age_s > c.fault_after_s) return robot::DeviceStatus::kFault;
  if (age_s > c.stale_after_s) return robot::DeviceStatus::kDegraded;
  return robot::DeviceStatus::kOk;
}

}  // namespace satyrr::robot_io
