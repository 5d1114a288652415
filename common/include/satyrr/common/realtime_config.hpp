#pragma once
// Real-time settings of an agent's loop thread (the `realtime:` section), applied by
// satyrr::apply_realtime (satyrr/common/realtime.hpp, in satyrr::os).
#include <vector>

namespace satyrr {

struct RealtimeConfig {
  static constexpr int kMaxCpu = 1023;  // CPU_SETSIZE - 1 (checked where the affinity is applied)

  int sched_fifo_priority = 0;    // 0: stay SCHED_OTHER; 1..99: SCHED_FIFO
  std::vector<int> cpu_affinity;  // empty: any CPU
  bool lock_memory = true;        // mlockall(MCL_CURRENT | MCL_FUTURE)
  double rttime_limit_s = 0.5;    // RLIMIT_RTTIME: CPU time without blocking before SIGXCPU/SIGKILL

  // Throws std::invalid_argument naming the field (realtime.<field>) and the value.
  void validate() const;
};

}  // namespace satyrr
