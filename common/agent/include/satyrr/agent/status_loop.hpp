#pragma once
// The status side of an agent, run on the main thread while the real-time loop runs on its
// own: every 1 / status_rate_hz it calls tick() (which publishes what the agent publishes at a
// few Hz and returns its status line), prints the line, reports it to systemd, and kicks the
// systemd watchdog only while the loop thread keeps making progress. Returns on SIGINT,
// SIGTERM or SIGHUP, or once the --duration has elapsed since start_mono_ns. Tells systemd
// READY before the first tick and STOPPING on return; the live status line is ended on return.
// `beat` (optional): something the status thread does more often than its tick, every
// beat.period_s on its own schedule (the HMI's OperatorControl check-in and its operator
// FIFO); a late beat is not caught up with a burst, the schedule moves on from now.
#include <cstdint>
#include <functional>
#include <string>

#include "satyrr/agent/agent_config.hpp"
#include "satyrr/agent/loop_thread.hpp"
#include "satyrr/agent/options.hpp"

namespace satyrr::agent {

struct StatusBeat {
  double period_s = 0.0;  // <= 0: none
  std::function<void()> beat;
};

void run_status_loop(const LoopConfig& loop, const AgentOptions& options, const LoopThread& rt_loop,
                     std::int64_t start_mono_ns, const std::function<std::string()>& tick,
                     const StatusBeat& beat = {});

}  // namespace satyrr::agent
