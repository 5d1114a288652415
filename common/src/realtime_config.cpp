#include "satyrr/common/realtime_config.hpp"

#include <string>

#include "satyrr/common/field_check.hpp"

namespace satyrr {

void RealtimeConfig::validate() const {
  const FieldCheck f("realtime");
  f.range("sched_fifo_priority", std::int64_t{sched_fifo_priority}, 0, 99);
  f.range("dds_sched_fifo_priority", std::int64_t{dds_sched_fifo_priority}, 0, 99);
  f.require(dds_sched_fifo_priority == 0 || dds_sched_fifo_priority < sched_fifo_priority, "dds_sched_fifo_priority",
            "must be 0 or below sched_fifo_priority (" + std::to_string(sched_fifo_priority) + "), so a DDS thread " +
                "never preempts the loop (got " + std::to_string(dds_sched_fifo_priority) + ")");
  for (std::size_t i = 0; i < cpu_affinity.size(); ++i) {
    f.range("cpu_affinity[" + std::to_string(i) + "]", std::int64_t{cpu_affinity[i]}, 0, kMaxCpu);
  }
  f.range("rttime_limit_s", rttime_limit_s, Range::closed(0.01, 60.0));
}

}  // namespace satyrr
