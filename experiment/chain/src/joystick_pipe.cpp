#include "joystick_pipe.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <system_error>

namespace satyrr::experiment {
namespace {

constexpr double kAxisFullScale = 32767.0;  // s16 value of a full deflection
constexpr std::uint8_t kEventAxis = 0x02;   // JS_EVENT_AXIS
constexpr std::uint8_t kEventInit = 0x80;   // JS_EVENT_INIT
constexpr std::size_t kEventBytes = 8;

}  // namespace

JoystickPipe::JoystickPipe() {
  int fds[2];
  if (::pipe2(fds, O_NONBLOCK | O_CLOEXEC) != 0) {
    throw std::system_error(errno, std::generic_category(), "pipe2");
  }
  read_fd_ = fds[0];
  write_.reset(fds[1]);
}

int JoystickPipe::take_read_fd() noexcept { return read_fd_; }

void JoystickPipe::axis(int number, double value, bool init) noexcept {
  const auto v =
      static_cast<std::int16_t>(std::lround(std::clamp(value, -1.0, 1.0) * kAxisFullScale));
  std::uint8_t e[kEventBytes] = {};
  const std::uint32_t t = time_ms_++;
  std::memcpy(e, &t, 4);
  std::memcpy(e + 4, &v, 2);
  e[6] = static_cast<std::uint8_t>(kEventAxis | (init ? kEventInit : 0x00));
  e[7] = static_cast<std::uint8_t>(number);
  [[maybe_unused]] const ssize_t n = ::write(write_.get(), e, sizeof e);
}

PipedJoystick::PipedJoystick(const hmi_io::JoystickAxes& a)
    : device(pipe.take_read_fd(), a), axes(a) {
  pipe.axis(axes.axis_px, 0.0, true);
  pipe.axis(axes.axis_gamma, 0.0, true);
}

void PipedJoystick::deflect(double forward, double twist) noexcept {
  pipe.axis(axes.axis_px, axes.invert_px ? -forward : forward, false);
  pipe.axis(axes.axis_gamma, axes.invert_gamma ? -twist : twist, false);
}

}  // namespace satyrr::experiment
