#pragma once
// Real-time settings of an agent (the `realtime:` section): its loop thread's, applied by
// satyrr::apply_realtime, and its DDS threads', applied by satyrr::apply_dds_realtime on the
// thread that creates the DDS entities (satyrr/common/realtime.hpp, in satyrr::os). Each key
// is written once, in the field table below (satyrr/common/config_fields.hpp).
#include <vector>

#include "satyrr/common/config_fields.hpp"
#include "satyrr/common/range.hpp"

namespace satyrr {

struct RealtimeConfig {
  static constexpr int kMaxCpu = 1023;  // CPU_SETSIZE - 1 (checked where the affinity is applied)

  int sched_fifo_priority = 0;  // loop thread. 0: stay SCHED_OTHER; 1..99: SCHED_FIFO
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

template <class V, fields::Of<RealtimeConfig> C>
void visit_fields(V& v, C& c) {
  v.integer("sched_fifo_priority", c.sched_fifo_priority, 0, 99,
            "loop thread. 0: stay SCHED_OTHER; 1..99: SCHED_FIFO");
  v.integer("dds_sched_fifo_priority", c.dds_sched_fifo_priority, 0, 99,
            "Fast DDS's threads. 0: SCHED_OTHER; else SCHED_FIFO strictly below the loop's");
  v.integers("cpu_affinity", c.cpu_affinity, 0, RealtimeConfig::kMaxCpu,
             "the loop thread's CPUs; empty: any CPU");
  v.boolean("lock_memory", c.lock_memory, "mlockall(MCL_CURRENT | MCL_FUTURE)");
  v.number("rttime_limit_s", c.rttime_limit_s, Range::closed(0.01, 60.0),
           "RLIMIT_RTTIME: CPU time without blocking before SIGXCPU/SIGKILL");
}

}  // namespace satyrr
