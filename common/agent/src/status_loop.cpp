#include "satyrr/agent/status_loop.hpp"

#include "satyrr/agent/process.hpp"
#include "satyrr/agent/status_printer.hpp"
#include "satyrr/agent/systemd_notify.hpp"
#include "satyrr/common/clock.hpp"

namespace satyrr::agent {

void run_status_loop(const LoopConfig& loop, const AgentOptions& options, const LoopThread& rt_loop,
                     std::int64_t start_mono_ns, const std::function<std::string()>& tick) {
  SystemdNotifier notifier = SystemdNotifier::from_environment();
  LoopProgressGate gate;
  notifier.ready();
  StatusPrinter status(!options.quiet, 1.0);
  const int tick_ms = static_cast<int>(1000.0 / loop.status_rate_hz);
  for (;;) {
    const int sig = wait_for_shutdown_signal(tick_ms);
    const std::int64_t now = mono_now_ns();
    const std::string line = tick();
    if (gate.progressed(rt_loop.cycles())) notifier.watchdog();
    notifier.status(line);
    status.update(line, now);
    if (sig != 0) break;
    if (options.duration_s > 0.0 && static_cast<double>(now - start_mono_ns) * 1e-9 >= options.duration_s) break;
  }
  notifier.stopping();
  status.finish();
}

}  // namespace satyrr::agent
