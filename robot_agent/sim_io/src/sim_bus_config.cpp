#include "satyrr/robot_sim_io/sim_bus_config.hpp"

#include <limits>
#include <string>

#include "satyrr/common/field_check.hpp"

namespace satyrr::robot_sim_io {

namespace {
const Range kProbability{0.0, 1.0, true, false};
}

void SimBusConfig::validate() const {
  const FieldCheck f("sim_bus");
  f.range("latency_s", latency_s, Range::closed(0.0, 0.1));
  f.range("drop_probability", drop_probability, kProbability);
  f.range("firmware_timeout_s", firmware_timeout_s, Range::closed(0.0, 10.0));
  f.require(firmware_timeout_s == 0.0 || firmware_timeout_s > 2.0 * latency_s, "firmware_timeout_s",
            "must exceed a command-reply round trip (2 x latency_s) or be 0");
  constexpr auto kMaxSeed = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
  f.require(seed <= kMaxSeed, "seed", "must be in [0, " + std::to_string(kMaxSeed) + "]");
  const FieldCheck i = f.at("imu");
  i.range("max_chunks", std::int64_t{imu.max_chunks}, 1, 64);
  i.range("garbage_probability", imu.garbage_probability, kProbability);
  i.range("garbage_max_bytes", std::int64_t{imu.garbage_max_bytes}, 1, 64);
  i.range("corrupt_probability", imu.corrupt_probability, kProbability);
}

}  // namespace satyrr::robot_sim_io
