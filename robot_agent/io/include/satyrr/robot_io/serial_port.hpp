#pragma once
// Raw serial port (termios): 8N1, no flow control, no echo or line processing, VMIN=0
// VTIME=0, opened O_NONBLOCK. read_some() never blocks. Construction throws naming the
// port and the errno text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "satyrr/common/unique_fd.hpp"

namespace satyrr::robot_io {

class SerialPort {
 public:
  SerialPort(const std::string& path, int baud);
  // Bytes read (0 when nothing is pending), -1 on error.
  long read_some(std::uint8_t* buffer, std::size_t capacity) noexcept;
  int fd() const { return fd_.get(); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  UniqueFd fd_;
};

}  // namespace satyrr::robot_io
