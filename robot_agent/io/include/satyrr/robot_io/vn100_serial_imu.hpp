#pragma once
// robot::Imu over a VN-100 on a serial port: each poll() reads what the port has, feeds
// the parser and maps the newest packet to an ImuSample with accept_vn100_packet
// (vn100_imu_sample.hpp: the mapping the simulated packet IMU shares).
// The sample is stamped with its own TimeStartup mapped to the host clock (SensorClockMap
// over the poll times of the reads that completed the packets), so a sample read late keeps
// its true age; poll() returns
// kDegraded when the newest sample is older than stale_after_s, kFault after fault_after_s
// (or before any sample). Packets the sample check refuses (NaN, out of range, frozen
// TimeStartup) are no sample: a sensor sending only those degrades and faults the same way.
#include <array>

#include "satyrr/robot/imu.hpp"
#include "satyrr/robot_io/robot_io_config.hpp"
#include "satyrr/robot_io/serial_port.hpp"
#include "satyrr/robot_io/vn100_imu_sample.hpp"
#include "satyrr/robot_io/vn100_parser.hpp"

namespace satyrr::robot_io {

class Vn100SerialImu final : public robot::Imu {
 public:
  explicit Vn100SerialImu(const ImuConfig& config);  // opens config.port at config.baud
  robot::DeviceStatus poll(std::int64_t now_mono_ns, robot::ImuSample& latest) noexcept override;
  const Vn100ParserStats& parser_stats() const { return parser_.stats(); }
  const Vn100SampleCheckStats& sample_check_stats() const { return check_.stats(); }

 private:
  ImuConfig config_;
  SerialPort port_;
  Vn100Parser parser_;
  Vn100SampleCheck check_;
  SensorClockMap clock_;
  std::array<std::uint8_t, 512> buffer_{};
};

}  // namespace satyrr::robot_io
