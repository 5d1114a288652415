#include "satyrr/robot_io/can_budget.hpp"

#include <cstdio>
#include <stdexcept>

namespace satyrr::robot_io {

std::size_t can_frame_bits(std::size_t data_bytes, bool worst_case_stuffing) {
  const std::size_t raw = 47 + 8 * data_bytes;
  const std::size_t stuffed_region = 34 + 8 * data_bytes;
  return worst_case_stuffing ? raw + (stuffed_region - 1) / 4 : raw;
}

CanBudget can_budget(std::size_t motors, double rate_hz, double bitrate_bps) {
  CanBudget b;
  b.bits_per_cycle = motors * (can_frame_bits(8, true) + can_frame_bits(6, true));
  b.cycle_time_s = static_cast<double>(b.bits_per_cycle) / bitrate_bps;
  b.utilisation = b.cycle_time_s * rate_hz;
  return b;
}

void check_can_budget(std::size_t motors, double rate_hz, double bitrate_bps,
                      double max_utilisation, const std::string& bus_name) {
  const CanBudget b = can_budget(motors, rate_hz, bitrate_bps);
  if (b.utilisation <= max_utilisation) return;
  char msg[400];
  std::snprintf(
      msg, sizeof msg,
      "CAN budget on %s: %zu motors x 250 bits (command + reply, worst-case stuffing) = %zu bits "
      "= %.3f ms per cycle at %.0f bit/s; at %.1f Hz that is %.0f%% of the bus, above the "
      "configured limit of %.0f%%: lower the rate, split the motors over two buses or raise the "
      "bitrate",
      bus_name.c_str(), motors, b.bits_per_cycle, b.cycle_time_s * 1e3, bitrate_bps, rate_hz,
      b.utilisation * 100.0, max_utilisation * 100.0);
  throw std::invalid_argument(msg);
}

}  // namespace satyrr::robot_io
