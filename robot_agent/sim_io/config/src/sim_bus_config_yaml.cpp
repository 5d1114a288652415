#include "satyrr/robot_sim_io/sim_bus_config_yaml.hpp"

namespace satyrr::robot_sim_io {

using config::Range;

namespace {
const Range kProbability{0.0, 1.0, true, false};
}

SimBusConfig parse_sim_bus_config(config::ConfigSection s) {
  SimBusConfig c;
  c.latency_s = s.number("latency_s", c.latency_s, Range::closed(0.0, 0.1));
  c.drop_probability = s.number("drop_probability", c.drop_probability, kProbability);
  c.firmware_timeout_s = s.number("firmware_timeout_s", c.firmware_timeout_s, Range::closed(0.0, 10.0));
  if (c.firmware_timeout_s > 0.0 && c.firmware_timeout_s <= 2.0 * c.latency_s) {
    s.fail("firmware_timeout_s", "must exceed a command-reply round trip (2 x latency_s) or be 0");
  }
  c.seed = static_cast<std::uint64_t>(s.integer("seed", 1, 0, INT64_MAX));
  auto imu = s.section("imu");
  c.imu.max_chunks = static_cast<int>(imu.integer("max_chunks", c.imu.max_chunks, 1, 64));
  c.imu.garbage_probability = imu.number("garbage_probability", c.imu.garbage_probability, kProbability);
  c.imu.garbage_max_bytes = static_cast<int>(imu.integer("garbage_max_bytes", c.imu.garbage_max_bytes, 1, 64));
  c.imu.corrupt_probability = imu.number("corrupt_probability", c.imu.corrupt_probability, kProbability);
  imu.finish();
  s.finish();
  return config::validated(s, c);
}

}  // namespace satyrr::robot_sim_io
