#include "satyrr/agent/status_loop.hpp"

#include <algorithm>

#include "satyrr/agent/process.hpp"
#include "satyrr/agent/status_printer.hpp"
#include "satyrr/agent/systemd_notify.hpp"
#include "satyrr/common/clock.hpp"

namespace satyrr::agent {

namespace {

// Next time of a periodic schedule after `now`: one period on, or from now when late.
std::int64_t next_after(std::int64_t due, std::int64_t period, std::int64_t now) {
  due += period;
  return due <= now ? now + period : due;
}

}  // namespace

void run_status_loop(const LoopConfig& loop, const AgentOptions& options, const LoopThread& rt_loop,
                     std::int64_t start_mono_ns, const std::function<std::string()>& tick,
                     const StatusBeat& beat) {
  SystemdNotifier notifier = SystemdNotifier::from_environment();
  LoopProgressGate gate;
  notifier.ready();
  StatusPrinter status(!options.quiet, 1.0);
  const auto tick_ns = static_cast<std::int64_t>(1e9 / loop.status_rate_hz);
  const bool beating = beat.period_s > 0.0 && beat.beat;
  const auto beat_ns = static_cast<std::int64_t>(beat.period_s * 1e9);
  std::int64_t next_tick = mono_now_ns() + tick_ns;
  std::int64_t next_beat = beating ? mono_now_ns() : next_tick;
  for (;;) {
    const std::int64_t due = beating ? std::min(next_tick, next_beat) : next_tick;
    const std::int64_t wait_ns = std::max<std::int64_t>(0, due - mono_now_ns());
    const int sig = wait_for_shutdown_signal(static_cast<int>((wait_ns + 999'999) / 1'000'000));
    std::int64_t now = mono_now_ns();
    if (beating && (now >= next_beat || sig != 0)) {
      beat.beat();
      next_beat = next_after(next_beat, beat_ns, now);
    }
    if (now < next_tick && sig == 0) continue;
    next_tick = next_after(next_tick, tick_ns, now);
    const std::string line = tick();
    if (gate.progressed(rt_loop.cycles())) notifier.watchdog();
    notifier.status(line);
    status.update(line, now);
    if (sig != 0) break;
    if (options.duration_s > 0.0 &&
        static_cast<double>(now - start_mono_ns) * 1e-9 >= options.duration_s)
      break;
  }
  notifier.stopping();
  status.finish();
}

}  // namespace satyrr::agent
