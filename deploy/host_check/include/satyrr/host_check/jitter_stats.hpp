#pragma once
// Summary of measured timer wake-up lateness (actual wake-up minus absolute deadline).
#include <cstdint>
#include <vector>

namespace satyrr::host_check {

struct JitterStats {
  std::size_t samples = 0;
  double p50_us = 0.0;
  double p99_us = 0.0;
  double max_us = 0.0;
  double period_us = 0.0;
  double duration_s = 0.0;
  bool sched_fifo = false;  // measured at SCHED_FIFO (else SCHED_OTHER)
};

// Nearest-rank percentiles over `lateness_ns` (sorted in place). Empty input: samples 0.
JitterStats jitter_stats(std::vector<std::int64_t>& lateness_ns);

}  // namespace satyrr::host_check
