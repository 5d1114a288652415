#pragma once
// Live status line: rewritten in place on a terminal, one line per interval otherwise
// (logs, CI). Runs on the status thread, never in the loop.
#include <cstdint>
#include <string>

namespace satyrr::agent {

class StatusPrinter {
 public:
  StatusPrinter(bool enabled, double log_interval_s);
  void update(const std::string& line, std::int64_t now_mono_ns);
  // Ends the in-place line so later output starts on a fresh line.
  void finish();

 private:
  bool enabled_;
  bool tty_;
  std::int64_t interval_ns_;
  std::int64_t last_ns_ = 0;
  bool dirty_ = false;
};

}  // namespace satyrr::agent
