#include "satyrr/robot_io/sensor_clock_map.hpp"

#include <algorithm>

namespace satyrr::robot_io {

SensorClockMap::SensorClockMap(double window_s) noexcept
    : block_ns_(static_cast<std::uint64_t>(
          std::max(1.0, window_s * 1e9 / static_cast<double>(kBlocks)))) {}

void SensorClockMap::restart(std::uint64_t sensor_ns) noexcept {
  block_used_.fill(false);
  current_ = 0;
  block_start_ns_ = sensor_ns;
}

std::int64_t SensorClockMap::to_host_ns(std::uint64_t sensor_ns,
                                        std::int64_t read_mono_ns) noexcept {
  if (!started_) {
    restart(sensor_ns);
    started_ = true;
  } else if (sensor_ns < last_sensor_ns_ || sensor_ns - block_start_ns_ >= block_ns_ * kBlocks) {
    restart(sensor_ns);
    ++restarts_;
  } else {
    // Past the current block: drop the oldest ones (one per block boundary passed).
    while (sensor_ns - block_start_ns_ >= block_ns_) {
      current_ = (current_ + 1) % kBlocks;
      block_used_[static_cast<std::size_t>(current_)] = false;
      block_start_ns_ += block_ns_;
    }
  }
  last_sensor_ns_ = sensor_ns;
  const std::int64_t candidate = read_mono_ns - static_cast<std::int64_t>(sensor_ns);
  const auto c = static_cast<std::size_t>(current_);
  block_min_[c] = block_used_[c] ? std::min(block_min_[c], candidate) : candidate;
  block_used_[c] = true;
  offset_ns_ = candidate;
  for (std::size_t b = 0; b < block_min_.size(); ++b) {
    if (block_used_[b]) offset_ns_ = std::min(offset_ns_, block_min_[b]);
  }
  return static_cast<std::int64_t>(sensor_ns) + offset_ns_;
}

}  // namespace satyrr::robot_io
