#include "satyrr/common/realtime_config.hpp"

#include <string>

#include "satyrr/common/field_check.hpp"

namespace satyrr {

void RealtimeConfig::validate() const {
  const FieldCheck f("realtime");
  fields::validate_fields(*this, f);
  // Written once, here: the YAML reader reports it through config::validated().
  f.require(dds_sched_fifo_priority == 0 || dds_sched_fifo_priority < sched_fifo_priority,
            "dds_sched_fifo_priority",
            "must be 0 or below sched_fifo_priority (" + std::to_string(sched_fifo_priority) +
                "), so a DDS thread never preempts the loop (got " +
                std::to_string(dds_sched_fifo_priority) + ")");
}

}  // namespace satyrr
