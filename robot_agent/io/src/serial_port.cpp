#include "satyrr/robot_io/serial_port.hpp"

#include <fcntl.h>
#include <termios.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace satyrr::robot_io {

namespace {
speed_t speed_of(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 921600:
      return B921600;
    default:
      return B0;
  }
}
}  // namespace

SerialPort::SerialPort(const std::string& path, int baud) : path_(path) {
  const speed_t speed = speed_of(baud);
  if (speed == B0)
    throw std::runtime_error("serial " + path + ": unsupported baud " + std::to_string(baud));
  fd_ = UniqueFd(::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC));
  if (!fd_.valid()) throw std::runtime_error("serial " + path + ": open: " + std::strerror(errno));
  termios t{};
  if (::tcgetattr(fd_.get(), &t) != 0)
    throw std::runtime_error("serial " + path + ": tcgetattr: " + std::strerror(errno));
  ::cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
  t.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  if (::cfsetispeed(&t, speed) != 0 || ::cfsetospeed(&t, speed) != 0 ||
      ::tcsetattr(fd_.get(), TCSANOW, &t) != 0) {
    throw std::runtime_error("serial " + path + ": setting " + std::to_string(baud) +
                             " 8N1 raw: " + std::strerror(errno));
  }
  ::tcflush(fd_.get(), TCIFLUSH);
}

long SerialPort::read_some(std::uint8_t* buffer, std::size_t capacity) noexcept {
  const ssize_t n = ::read(fd_.get(), buffer, capacity);
  if (n >= 0) return n;
  return (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) ? 0 : -1;
}

}  // namespace satyrr::robot_io
