#pragma once
// A sensor's own clock mapped to the host's (CLOCK_MONOTONIC), so that a sample's age is
// counted from when the sensor measured it, not from when the host happened to read it
// (VN-100: TimeStartup, ns since the sensor's start-up).
//
//   offset    = min over the window of (read time - sensor time)
//   host time = sensor time + offset
//
// Every read comes some transport delay d >= d_min after the measurement (serial bytes,
// USB, the poll period), so read - sensor = offset_true + d, and the minimum over a window
// is the best estimate of offset_true + d_min: the sample is placed at most d_min late,
// never early. A stalled read followed by a burst of old samples does not move the minimum,
// so the burst keeps its true (old) age; a sample is never placed after its own read time.
// The window (sensor time, window_s; kept as kBlocks block minima, the oldest block dropped
// as the sensor clock passes a block boundary) lets the estimate follow the drift between
// the two crystals (50 ppm = 50 us per second).
// The sensor clock going backwards (a sensor restart) restarts the estimate, and so does a
// jump forward by more than the window (then the first read after it sets the offset). Until
// an undelayed read has been seen (right after start-up or a restart) samples can look up
// to that first delay too fresh.
// Pure, no allocation, noexcept; times come in as arguments.
#include <array>
#include <cstdint>

namespace satyrr::robot_io {

class SensorClockMap {
 public:
  static constexpr int kBlocks = 8;

  explicit SensorClockMap(double window_s) noexcept;
  // One sample: its sensor time and the host time it was read at; returns its host time.
  std::int64_t to_host_ns(std::uint64_t sensor_ns, std::int64_t read_mono_ns) noexcept;

  bool started() const noexcept { return started_; }
  std::int64_t offset_ns() const noexcept { return offset_ns_; }  // host = sensor + offset
  std::uint64_t restarts() const noexcept { return restarts_; }   // not counting the first start

 private:
  void restart(std::uint64_t sensor_ns) noexcept;

  std::uint64_t block_ns_;
  bool started_ = false;
  std::uint64_t last_sensor_ns_ = 0;
  std::uint64_t block_start_ns_ = 0;  // sensor time where the current block began
  int current_ = 0;
  std::array<std::int64_t, kBlocks> block_min_{};
  std::array<bool, kBlocks> block_used_{};
  std::int64_t offset_ns_ = 0;
  std::uint64_t restarts_ = 0;
};

}  // namespace satyrr::robot_io
