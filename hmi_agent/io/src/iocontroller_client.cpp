#include "satyrr/hmi_io/iocontroller_client.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <cerrno>
#include <cmath>
#include <stdexcept>
#include <string>
#include <system_error>

#include "satyrr/common/clock.hpp"

namespace satyrr::hmi_io {

void IoControllerConfig::validate() const {
  if (!(max_age_s > 0.0) || !std::isfinite(max_age_s)) {
    throw std::invalid_argument("iocontroller: max_age_s must be > 0");
  }
  if (!(stream_epoch_silence_s > max_age_s) || !std::isfinite(stream_epoch_silence_s)) {
    throw std::invalid_argument("iocontroller: stream_epoch_silence_s must exceed max_age_s (" +
                                std::to_string(max_age_s) + " s)");
  }
}

IoControllerClient::IoControllerClient(const IoControllerConfig& c)
    : config_((c.validate(), c)), seq_(c.stream_epoch_silence_s) {
  fd_.reset(::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0));
  if (!fd_.valid()) throw std::system_error(errno, std::generic_category(), "iocontroller: socket");
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_addr.s_addr = htonl(INADDR_ANY);
  local.sin_port = htons(c.local_port);
  if (::bind(fd_.get(), reinterpret_cast<sockaddr*>(&local), sizeof local) != 0) {
    const int e = errno;
    throw std::system_error(e, std::generic_category(),
                            "iocontroller: bind UDP port " + std::to_string(c.local_port));
  }
  socklen_t len = sizeof local;
  ::getsockname(fd_.get(), reinterpret_cast<sockaddr*>(&local), &len);
  local_port_ = ntohs(local.sin_port);
  sockaddr_in remote{};
  remote.sin_family = AF_INET;
  remote.sin_port = htons(c.remote_port);
  if (::inet_pton(AF_INET, c.remote_host.c_str(), &remote.sin_addr) != 1 ||
      ::connect(fd_.get(), reinterpret_cast<sockaddr*>(&remote), sizeof remote) != 0) {
    const int e = errno;
    throw std::system_error(
        e, std::generic_category(),
        "iocontroller: connect to " + c.remote_host + ":" + std::to_string(c.remote_port));
  }
}

hmi::DeviceStatus IoControllerClient::read(satyrr::hmi::HmiRawSample& sample,
                                           std::int64_t now_mono_ns) noexcept {
  std::array<std::uint8_t, 128> buf;
  bool fresh = false;
  for (;;) {
    const ssize_t n = ::recv(fd_.get(), buf.data(), buf.size(), MSG_DONTWAIT);
    if (n < 0) {
      // ECONNREFUSED: the controller is not there (ICMP); keep going, staleness reports it.
      if (errno == EAGAIN || errno == EINTR || errno == ECONNREFUSED) break;
      return hmi::DeviceStatus::kIoError;
    }
    SensorFrame f;
    if (decode_sensor(std::span<const std::uint8_t>(buf.data(), static_cast<std::size_t>(n)), f) !=
        DecodeStatus::kOk) {
      ++counters_.corrupted;
      continue;
    }
    ++counters_.received;
    const IoSeqVerdict v = seq_.on_seq(f.seq, now_mono_ns);
    if (v == IoSeqVerdict::kLate || v == IoSeqVerdict::kRejected) continue;
    last_ = f;
    have_last_ = true;
    fresh = true;
    last_rx_mono_ns_ = now_mono_ns;
  }
  counters_.lost = seq_.lost();
  counters_.late = seq_.late();
  counters_.rejected = seq_.rejected();
  counters_.epochs = seq_.epochs();
  if (!fresh) {
    if (!have_last_ ||
        static_cast<double>(now_mono_ns - last_rx_mono_ns_) * 1e-9 > config_.max_age_s) {
      sample.valid = false;
      return hmi::DeviceStatus::kStale;
    }
    return hmi::DeviceStatus::kNoData;
  }
  for (std::size_t i = 0; i < 6; ++i) sample.load_cell_v[i] = last_.load_cell[i];
  sample.actuator_length_m = {last_.actuator_length_m[0], last_.actuator_length_m[1]};
  sample.sample_stamp_mono_ns = now_mono_ns;
  sample.sample_stamp_realtime_ns = satyrr::realtime_now_ns();
  const bool ok = (last_.status & kStatusCellsOk) && (last_.status & kStatusActuatorsOk) &&
                  !(last_.status & kStatusDriveFault);
  sample.valid = ok;
  return ok ? hmi::DeviceStatus::kOk : hmi::DeviceStatus::kFault;
}

hmi::DeviceStatus IoControllerClient::write(const std::array<double, 2>& force_n, bool enable,
                                            std::int64_t now_mono_ns) noexcept {
  CommandFrame c;
  c.flags = enable ? kCommandEnableDrives : 0;
  c.seq = ++command_seq_;
  c.send_stamp_ns = now_mono_ns;
  c.echo_sensor_seq = have_last_ ? last_.seq : 0;
  c.force_n = {static_cast<float>(force_n[0]), static_cast<float>(force_n[1])};
  std::array<std::uint8_t, kCommandFrameSize> buf;
  encode_command(c, buf);
  if (::send(fd_.get(), buf.data(), buf.size(), MSG_DONTWAIT) != static_cast<ssize_t>(buf.size())) {
    ++counters_.send_errors;
    return hmi::DeviceStatus::kIoError;
  }
  ++counters_.sent;
  return hmi::DeviceStatus::kOk;
}

}  // namespace satyrr::hmi_io
