#pragma once
// CAN bus time budget. A classic base-format frame with n data bytes has 47 + 8n bits
// (SOF, 11-bit id, RTR, IDE, r0, DLC, data, CRC 15 + delimiter, ACK 2, EOF 7, IFS 3); bit
// stuffing can add one bit per 4 of the 34 + 8n stuffed bits (SOF..CRC), worst case
// floor((34 + 8n - 1) / 4). Command (8 bytes): 111..135 bits; reply (6 bytes): 95..115.
// Utilisation = motors * (command + reply bits, worst case) * cycle rate / bitrate.
#include <cstddef>
#include <string>

namespace satyrr::robot_io {

std::size_t can_frame_bits(std::size_t data_bytes, bool worst_case_stuffing);

struct CanBudget {
  std::size_t bits_per_cycle = 0;  // worst case with stuffing
  double cycle_time_s = 0.0;       // time those bits take on the bus
  double utilisation = 0.0;        // cycle_time_s * rate_hz
};

CanBudget can_budget(std::size_t motors, double rate_hz, double bitrate_bps);

// Throws std::invalid_argument with the figures when utilisation exceeds the limit.
void check_can_budget(std::size_t motors, double rate_hz, double bitrate_bps,
                      double max_utilisation, const std::string& bus_name);

}  // namespace satyrr::robot_io
