#include "satyrr/robot_io/vn100_serial_imu.hpp"

#include <numbers>

namespace satyrr::robot_io {

void to_imu_sample(const Vn100Packet& p, const ImuConfig& m, robot::ImuSample& out) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  out.pitch_rad = m.pitch_sign * static_cast<double>(p.yaw_pitch_roll_deg[1]) * kDeg;
  out.roll_rad = static_cast<double>(p.yaw_pitch_roll_deg[2]) * kDeg;
  out.pitch_rate_radps =
      m.pitch_rate_sign * static_cast<double>(p.angular_rate_radps[static_cast<std::size_t>(m.pitch_rate_axis)]);
  out.yaw_rate_radps = static_cast<double>(p.angular_rate_radps[2]);
  ++out.sample_count;
  out.valid = true;
}

robot::DeviceStatus imu_status(const robot::ImuSample& s, std::int64_t now_mono_ns, const ImuConfig& c) {
  if (!s.valid) return robot::DeviceStatus::kFault;
  const double age_s = static_cast<double>(now_mono_ns - s.sample_stamp_mono_ns) * 1e-9;
  if (age_s > c.fault_after_s) return robot::DeviceStatus::kFault;
  if (age_s > c.stale_after_s) return robot::DeviceStatus::kDegraded;
  return robot::DeviceStatus::kOk;
}

Vn100SerialImu::Vn100SerialImu(const ImuConfig& config) : config_(config), port_(config.port, config.baud) {}

robot::DeviceStatus Vn100SerialImu::poll(std::int64_t now_mono_ns, robot::ImuSample& latest) noexcept {
  for (int reads = 0; reads < 8; ++reads) {
    const long n = port_.read_some(buffer_.data(), buffer_.size());
    if (n <= 0) break;
    parser_.feed(buffer_.data(), static_cast<std::size_t>(n), [&](const Vn100Packet& p) {
      if ((p.fields & (kVn100YawPitchRoll | kVn100AngularRate)) != (kVn100YawPitchRoll | kVn100AngularRate)) return;
      to_imu_sample(p, config_, latest);
      latest.sample_stamp_mono_ns = now_mono_ns;
    });
  }
  return imu_status(latest, now_mono_ns, config_);
}

}  // namespace satyrr::robot_io
