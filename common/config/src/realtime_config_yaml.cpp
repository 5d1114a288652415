#include "satyrr/common/realtime_config_yaml.hpp"

namespace satyrr {

RealtimeConfig parse_realtime_config(config::ConfigSection s) {
  RealtimeConfig c;
  c.sched_fifo_priority = static_cast<int>(s.integer("sched_fifo_priority", c.sched_fifo_priority, 0, 99));
  c.dds_sched_fifo_priority =
      static_cast<int>(s.integer("dds_sched_fifo_priority", c.dds_sched_fifo_priority, 0, 99));
  for (auto cpu : s.integers("cpu_affinity", {}, 0, RealtimeConfig::kMaxCpu)) c.cpu_affinity.push_back(static_cast<int>(cpu));
  c.lock_memory = s.boolean("lock_memory", c.lock_memory);
  c.rttime_limit_s = s.number("rttime_limit_s", c.rttime_limit_s, config::Range::closed(0.01, 60.0));
  s.finish();
  return config::validated(s, c);
}

}  // namespace satyrr
