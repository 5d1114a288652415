#pragma once
// Settings of the frame-level simulated devices (a `sim_bus:` section, parsed by
// satyrr::robot_sim_io_config: satyrr/robot_sim_io/sim_bus_config_yaml.hpp): the virtual CAN
// bus (one-way frame latency in simulated time, seeded frame drops, the simulated firmware's
// own CAN timeout) and the simulated VN-100 byte stream (random chunking, garbage between
// packets, corrupted packets: fault injection for tests). Probabilities in [0, 1). Each key
// is written once, in the field tables below (satyrr/common/config_fields.hpp); the member
// initialisers are the defaults.
#include <cstdint>
#include <limits>

#include "satyrr/common/config_fields.hpp"
#include "satyrr/common/range.hpp"

namespace satyrr::robot_sim_io {

struct SimImuStreamConfig {
  int max_chunks = 1;                // each packet is fed in 1..max_chunks random pieces
  double garbage_probability = 0.0;  // per packet: random bytes before it
  int garbage_max_bytes = 16;        // 1..64 bytes when it happens
  double corrupt_probability = 0.0;  // per packet: one bit flipped after the header (CRC failure)
};

struct SimBusConfig {
  double latency_s = 0.0001;  // per frame, one way: a reply arrives 2 x latency after its command
  double drop_probability = 0.0;  // per frame, both directions
  double firmware_timeout_s =
      0.05;  // assumed; no frame for this long: the firmware zeroes its command (0: none)
  std::uint64_t seed = 1;  // drops, garbage and corruption are reproducible
  SimImuStreamConfig imu;

  // Ranges and the firmware timeout against the round trip; throws std::invalid_argument
  // naming the field ("sim_bus.imu.max_chunks") and the value. FrameLevelSimDevices
  // validates the config it is given.
  void validate() const;
};

// A probability per event: [0, 1).
inline Range probability_range() { return {0.0, 1.0, true, false}; }

template <class V, fields::Of<SimImuStreamConfig> C>
void visit_fields(V& v, C& c) {
  v.integer("max_chunks", c.max_chunks, 1, 64, "each packet is fed in 1..max_chunks random pieces");
  v.number("garbage_probability", c.garbage_probability, probability_range(),
           "per packet: random bytes before it");
  v.integer("garbage_max_bytes", c.garbage_max_bytes, 1, 64, "1..this many garbage bytes");
  v.number("corrupt_probability", c.corrupt_probability, probability_range(),
           "per packet: one bit flipped after the header (CRC failure)");
}

template <class V, fields::Of<SimBusConfig> C>
void visit_fields(V& v, C& c) {
  v.number("latency_s", c.latency_s, Range::closed(0.0, 0.1),
           "per frame, one way: a reply arrives 2 x latency after its command");
  v.number("drop_probability", c.drop_probability, probability_range(),
           "per frame, both directions");
  v.number("firmware_timeout_s", c.firmware_timeout_s, Range::closed(0.0, 10.0),
           "no frame for this long: the firmware zeroes its command (0: none)");
  v.integer("seed", c.seed, 0, std::numeric_limits<std::int64_t>::max(),
            "drops, garbage and corruption are reproducible");
  v.section("imu", c.imu, "the simulated VN-100 byte stream (fault injection)");
}
// The firmware timeout longer than a command-reply round trip.
void check_rules(const SimBusConfig& c, const fields::RuleCheck& r);

}  // namespace satyrr::robot_sim_io
