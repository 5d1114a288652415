#include "operator_fifo.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace satyrr::hmi {

OperatorFifo::OperatorFifo(const std::string& path) : path_(path) {
  if (mkfifo(path.c_str(), 0660) != 0 && errno != EEXIST) {
    throw std::runtime_error("cannot create the operator FIFO " + path + ": " +
                             std::strerror(errno));
  }
  struct stat st {};
  if (stat(path.c_str(), &st) != 0 || !S_ISFIFO(st.st_mode)) {
    throw std::runtime_error("operator FIFO " + path + " exists and is not a FIFO");
  }
  // O_RDWR keeps a writer end open ourselves, so a writer that closes never gives EOF.
  fd_.reset(open(path.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC));
  if (!fd_.valid())
    throw std::runtime_error("cannot open the operator FIFO " + path + ": " + std::strerror(errno));
}

std::vector<std::string> OperatorFifo::poll() {
  std::vector<std::string> lines;
  char buf[256];
  for (;;) {
    const ssize_t n = read(fd_.get(), buf, sizeof(buf));
    if (n <= 0) break;
    pending_.append(buf, static_cast<std::size_t>(n));
  }
  std::size_t pos = 0;
  while ((pos = pending_.find('\n')) != std::string::npos) {
    std::string line = pending_.substr(0, pos);
    pending_.erase(0, pos + 1);
    const auto b = line.find_first_not_of(" \t\r");
    const auto e = line.find_last_not_of(" \t\r");
    if (b != std::string::npos) lines.push_back(line.substr(b, e - b + 1));
  }
  return lines;
}

}  // namespace satyrr::hmi
