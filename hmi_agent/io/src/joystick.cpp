#include "satyrr/hmi_io/joystick.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

namespace satyrr::hmi_io {
namespace {
constexpr std::uint8_t kButton = 0x01, kAxis = 0x02, kInit = 0x80;
}

void JoystickParser::apply(const std::uint8_t* e) noexcept {
  std::uint32_t t;
  std::int16_t v;
  std::memcpy(&t, e, 4);
  std::memcpy(&v, e + 4, 2);
  const std::uint8_t type = e[6], n = e[7];
  last_time_ms_ = t;
  if (type & kInit) init_seen_ = true;
  const std::uint8_t kind = static_cast<std::uint8_t>(type & ~kInit);
  if (kind == kAxis && n < kMaxAxes) {
    const double x = static_cast<double>(v) / 32767.0;
    axes_[n] = x < -1.0 ? -1.0 : (x > 1.0 ? 1.0 : x);
  } else if (kind == kButton && n < kMaxButtons) {
    buttons_[n] = v != 0;
  }
}

int JoystickParser::feed(std::span<const std::uint8_t> bytes) noexcept {
  int events = 0;
  for (std::uint8_t b : bytes) {
    partial_[partial_len_++] = b;
    if (partial_len_ == partial_.size()) {
      apply(partial_.data());
      partial_len_ = 0;
      ++events;
    }
  }
  return events;
}

satyrr::hmi::JoystickState joystick_state(const JoystickParser& p, const JoystickAxes& a,
                                          bool connected) noexcept {
  satyrr::hmi::JoystickState s;
  s.connected = connected && p.initialised();
  s.forward = (a.invert_px ? -1.0 : 1.0) * p.axis(a.axis_px);
  s.twist = (a.invert_gamma ? -1.0 : 1.0) * p.axis(a.axis_gamma);
  return s;
}

JoystickDevice::JoystickDevice(const std::string& path, const JoystickAxes& axes)
    : fd_(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)), axes_(axes) {
  if (!fd_.valid())
    throw std::system_error(errno, std::generic_category(), "joystick: cannot open " + path);
}

JoystickDevice::JoystickDevice(int fd, const JoystickAxes& axes) : fd_(fd), axes_(axes) {}

satyrr::hmi::JoystickState JoystickDevice::poll() noexcept {
  std::array<std::uint8_t, 256> buf;
  while (fd_.valid()) {
    const ssize_t n = ::read(fd_.get(), buf.data(), buf.size());
    if (n > 0) {
      parser_.feed(std::span<const std::uint8_t>(buf.data(), static_cast<std::size_t>(n)));
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) break;
    fd_.reset();  // EOF or ENODEV (unplugged): disconnected for good
  }
  return joystick_state(parser_, axes_, fd_.valid());
}

}  // namespace satyrr::hmi_io
