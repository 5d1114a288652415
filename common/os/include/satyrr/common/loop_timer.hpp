#pragma once
// Periodic loop timing on an absolute CLOCK_MONOTONIC deadline.
//
// Overrun policy (pure, see next_deadline): the next deadline is the previous one plus one
// period; if the step ran so long that one or more whole deadlines already passed, those
// periods are skipped (counted as overruns) and the loop re-phases onto the grid instead of
// running a burst of catch-up steps.
#include <cstdint>

#include "satyrr/common/histogram.hpp"

namespace satyrr {

struct DeadlineAdvance {
  std::int64_t next_deadline_ns;
  std::int64_t skipped_periods;
};

// Pure: the deadline after `deadline_ns` given the time `now_ns` when the step finished.
DeadlineAdvance next_deadline(std::int64_t deadline_ns, std::int64_t now_ns,
                              std::int64_t period_ns);

struct LoopStats {
  std::uint64_t cycles = 0;
  std::uint64_t overruns = 0;  // periods skipped because a step ran past the next deadline
  Histogram lateness_ns;       // wake-up time minus deadline
  Histogram step_ns;           // duration of the step
};

class LoopTimer {
 public:
  explicit LoopTimer(std::int64_t period_ns);
  // Sets the first deadline one period from now.
  void start();
  // Sleeps until the current deadline; returns the wake-up lateness in ns.
  std::int64_t wait();
  // Call after the step: records its duration and moves to the next deadline.
  void finish_step();
  std::int64_t period_ns() const { return period_ns_; }
  std::int64_t deadline_ns() const { return deadline_ns_; }
  const LoopStats& stats() const { return stats_; }

 private:
  std::int64_t period_ns_;
  std::int64_t deadline_ns_ = 0;
  std::int64_t wake_ns_ = 0;
  LoopStats stats_;
};

}  // namespace satyrr
