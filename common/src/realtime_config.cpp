#include "satyrr/common/realtime_config.hpp"

#include <string>

#include "satyrr/common/field_check.hpp"

namespace satyrr {

void RealtimeConfig::validate() const {
  const FieldCheck f("realtime");
  f.range("sched_fifo_priority", std::int64_t{sched_fifo_priority}, 0, 99);
  for (std::size_t i = 0; i < cpu_affinity.size(); ++i) {
    f.range("cpu_affinity[" + std::to_string(i) + "]", std::int64_t{cpu_affinity[i]}, 0, kMaxCpu);
  }
  f.range("rttime_limit_s", rttime_limit_s, Range::closed(0.01, 60.0));
}

}  // namespace satyrr
