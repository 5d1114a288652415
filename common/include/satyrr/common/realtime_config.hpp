#pragma once
// Real-time settings of an agent (the `realtime:` section): its loop thread's, applied by
// satyrr::apply_realtime, and its DDS threads', applied by satyrr::apply_dds_realtime on the
// thread that creates the DDS entities (satyrr/common/realtime.hpp, in satyrr::os).
#include <vector>

namespace satyrr {

struct RealtimeConfig {
  static constexpr int kMaxCpu = 1023;  // CPU_SETSIZE - 1 (checked where the affinity is applied)

  int sched_fifo_priority = 0;    // loop thread. 0: stay SCHED_OTHER; 1..99: SCHED_FIFO
  // Fast DDS's threads (receive, event, listener, log). 0: SCHED_OTHER; else SCHED_FIFO
  // strictly below sched_fifo_priority, so they preempt normal work but never a control step.
  int dds_sched_fifo_priority = 0;
  std::vector<int> cpu_affinity;  // empty: any CPU
  bool lock_memory = true;        // mlockall(MCL_CURRENT | MCL_FUTURE)
  double rttime_limit_s = 0.5;    // RLIMIT_RTTIME: CPU time without blocking before SIGXCPU/SIGKILL

  // Throws std::invalid_argument naming the field (realtime.<field>) and the value; a DDS
  // priority at or above the loop's (or with the loop at SCHED_OTHER) is refused.
  void validate() const;
};

}  // namespace satyrr
