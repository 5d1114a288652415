#include "satyrr/robot_io/vn100_serial_imu.hpp"

namespace satyrr::robot_io {

Vn100SerialImu::Vn100SerialImu(const ImuConfig& config)
    : config_(config),
      port_(config.port, config.baud),
      check_(config),
      clock_(config.time_offset_window_s) {}

robot::DeviceStatus Vn100SerialImu::poll(std::int64_t now_mono_ns,
                                         robot::ImuSample& latest) noexcept {
  for (int reads = 0; reads < 8; ++reads) {
    const long n = port_.read_some(buffer_.data(), buffer_.size());
    if (n <= 0) break;
    parser_.feed(buffer_.data(), static_cast<std::size_t>(n), [&](const Vn100Packet& p) {
      accept_vn100_packet(p, config_, now_mono_ns, check_, clock_, latest);
    });
  }
  return imu_status(latest, now_mono_ns, config_);
}

}  // namespace satyrr::robot_io
