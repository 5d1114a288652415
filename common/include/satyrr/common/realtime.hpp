#pragma once
// Real-time settings for the calling thread (the loop thread only: Fast DDS 2.9.1 threads
// inherit the policy of the thread that creates them, so DDS entities are created first on
// a normal thread). Refusals are warnings, never aborts: a laptop without RT rights still
// runs, just with worse timing.
#include <string>
#include <vector>

#include "satyrr/common/config_reader.hpp"

namespace satyrr {

struct RealtimeConfig {
  int sched_fifo_priority = 0;   // 0: stay SCHED_OTHER; 1..99: SCHED_FIFO
  std::vector<int> cpu_affinity;  // empty: any CPU
  bool lock_memory = true;        // mlockall(MCL_CURRENT | MCL_FUTURE)
  double rttime_limit_s = 0.5;    // RLIMIT_RTTIME: CPU time without blocking before SIGXCPU/SIGKILL
};

RealtimeConfig parse_realtime_config(config::ConfigSection s);

// Applies `cfg` to the calling thread and process; returns the warnings (empty: all applied).
// Always sets the thread's timer slack to 1 ns.
std::vector<std::string> apply_realtime(const RealtimeConfig& cfg);

}  // namespace satyrr
