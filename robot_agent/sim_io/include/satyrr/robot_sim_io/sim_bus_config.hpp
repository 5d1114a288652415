#pragma once
// Settings of the frame-level simulated devices (a `sim_bus:` section, parsed by
// satyrr::robot_sim_io_config: satyrr/robot_sim_io/sim_bus_config_yaml.hpp): the virtual CAN
// bus (one-way frame latency in simulated time, seeded frame drops, the simulated firmware's
// own CAN timeout) and the simulated VN-100 byte stream (random chunking, garbage between
// packets, corrupted packets: fault injection for tests). Probabilities in [0, 1).
#include <cstdint>

namespace satyrr::robot_sim_io {

struct SimImuStreamConfig {
  int max_chunks = 1;                 // each packet is fed in 1..max_chunks random pieces
  double garbage_probability = 0.0;   // per packet: random bytes before it
  int garbage_max_bytes = 16;         // 1..64 bytes when it happens
  double corrupt_probability = 0.0;   // per packet: one bit flipped after the header (CRC failure)
};

struct SimBusConfig {
  double latency_s = 0.0001;          // per frame, one way: a reply arrives 2 x latency after its command
  double drop_probability = 0.0;      // per frame, both directions
  double firmware_timeout_s = 0.05;   // assumed; no frame for this long: the firmware zeroes its command (0: none)
  std::uint64_t seed = 1;             // drops, garbage and corruption are reproducible
  SimImuStreamConfig imu;

  // Ranges and the firmware timeout against the round trip; throws std::invalid_argument
  // naming the field ("sim_bus.imu.max_chunks") and the value. FrameLevelSimDevices
  // validates the config it is given.
  void validate() const;
};

}  // namespace satyrr::robot_sim_io
