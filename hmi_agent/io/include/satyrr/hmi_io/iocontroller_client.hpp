#pragma once
// hmi::HmiDevice backend for the lab's I/O controller (the paper's cRIO), over UDP protocol v1
// (IOCONTROLLER_PROTOCOL.md). Non-blocking: read() drains the socket and keeps the newest
// valid sensor frame. Sequence numbers are judged by IoSequenceCheck (wrap-aware): slightly
// older or repeated ones are "late" and dropped; far-off ones are "rejected" unless the
// stream has been silent for stream_epoch_silence_s (then: a new epoch, the controller
// rebooted); frames that fail to decode are "corrupted"; sequence gaps are "lost" (a gap
// later filled by a late frame is not counted as lost). The sample is stamped at reception with the
// caller's CLOCK_MONOTONIC `now` and CLOCK_REALTIME (the controller's own clock is not ours).
#include <cstdint>
#include <string>

#include "satyrr/common/unique_fd.hpp"
#include "satyrr/hmi/hmi_device.hpp"
#include "satyrr/hmi_io/io_sequence_check.hpp"
#include "satyrr/hmi_io/iocontroller_protocol.hpp"

namespace satyrr::hmi_io {

struct IoControllerConfig {
  std::string remote_host = "127.0.0.1";
  std::uint16_t remote_port = 47100;
  std::uint16_t local_port = 47101;  // 0: any
  double max_age_s = 0.02;
  // A sequence restarting far from the newest (a controller reboot) is accepted as a new
  // stream epoch once no datagram has been used for this long. Must exceed max_age_s.
  double stream_epoch_silence_s = 0.5;

  void validate() const;  // throws std::invalid_argument naming the field
};

class IoControllerClient final : public hmi::HmiDevice {
 public:
  explicit IoControllerClient(const IoControllerConfig& c);  // throws std::system_error

  hmi::DeviceStatus read(satyrr::hmi::HmiRawSample& sample,
                         std::int64_t now_mono_ns) noexcept override;
  hmi::DeviceStatus write(const std::array<double, 2>& force_n, bool enable_drives,
                          std::int64_t now_mono_ns) noexcept override;
  hmi::DeviceCounters counters() const noexcept override { return counters_; }
  std::uint32_t last_echo_command_seq() const noexcept { return last_.echo_command_seq; }
  std::uint16_t local_port() const noexcept { return local_port_; }

 private:
  UniqueFd fd_;
  IoControllerConfig config_;
  std::uint16_t local_port_ = 0;
  hmi::DeviceCounters counters_;
  SensorFrame last_;
  bool have_last_ = false;
  IoSequenceCheck seq_;
  std::int64_t last_rx_mono_ns_ = 0;
  std::uint32_t command_seq_ = 0;
};

}  // namespace satyrr::hmi_io
