#include "satyrr/common/loop_timer.hpp"

#include <cerrno>
#include <ctime>

#include "satyrr/common/clock.hpp"

namespace satyrr {

DeadlineAdvance next_deadline(std::int64_t deadline_ns, std::int64_t now_ns,
                              std::int64_t period_ns) {
  std::int64_t next = deadline_ns + period_ns;
  std::int64_t skipped = 0;
  if (now_ns >= next) {
    skipped = (now_ns - deadline_ns) / period_ns;
    next = deadline_ns + (skipped + 1) * period_ns;
  }
  return {next, skipped};
}

LoopTimer::LoopTimer(std::int64_t period_ns) : period_ns_(period_ns) {}

void LoopTimer::start() { deadline_ns_ = mono_now_ns() + period_ns_; }

std::int64_t LoopTimer::wait() {
  const timespec ts = to_timespec(deadline_ns_);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
  wake_ns_ = mono_now_ns();
  const std::int64_t late = wake_ns_ - deadline_ns_;
  stats_.lateness_ns.record(late);
  return late;
}

void LoopTimer::finish_step() {
  const std::int64_t now = mono_now_ns();
  stats_.step_ns.record(now - wake_ns_);
  ++stats_.cycles;
  const DeadlineAdvance adv = next_deadline(deadline_ns_, now, period_ns_);
  stats_.overruns += static_cast<std::uint64_t>(adv.skipped_periods);
  deadline_ns_ = adv.next_deadline_ns;
}

}  // namespace satyrr
