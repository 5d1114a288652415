#pragma once
// Limits the host check judges against (all overridable on its command line).
namespace satyrr::host_check {

struct Thresholds {
  // Timer wake-up lateness of a 1 kHz absolute-deadline loop, in µs.
  double jitter_p99_warn_us = 100.0;
  double jitter_p99_fail_us = 500.0;
  double jitter_max_warn_us = 300.0;
  double jitter_max_fail_us = 1000.0;  // one whole 1 kHz period
  // |system clock - reference| of the clock synchronisation daemon, in µs.
  double clock_offset_warn_us = 100.0;
  double clock_offset_fail_us = 1000.0;
  bool require_preempt_rt = false;     // a non-RT kernel is FAIL instead of WARN
  bool require_isolated_cpus = false;  // no isolated CPU is FAIL instead of WARN
  bool require_clock_sync = true;      // no synchronised clock is FAIL instead of WARN
};

}  // namespace satyrr::host_check
