#include "satyrr/agent/status_printer.hpp"

#include <unistd.h>

#include <cstdio>

namespace satyrr::agent {

StatusPrinter::StatusPrinter(bool enabled, double log_interval_s)
    : enabled_(enabled),
      tty_(isatty(STDOUT_FILENO) == 1),
      interval_ns_(static_cast<std::int64_t>(log_interval_s * 1e9)) {}

void StatusPrinter::update(const std::string& line, std::int64_t now_mono_ns) {
  if (!enabled_) return;
  if (tty_) {
    std::printf("\r\033[K%s", line.c_str());
    std::fflush(stdout);
    dirty_ = true;
  } else if (now_mono_ns - last_ns_ >= interval_ns_) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
    last_ns_ = now_mono_ns;
  }
}

void StatusPrinter::finish() {
  if (dirty_) std::printf("\n");
  dirty_ = false;
  std::fflush(stdout);
}

}  // namespace satyrr::agent
