#pragma once
// The lock-step chain's one time line: integer ns since the run's start, the same clock on
// both sides (the robot's plant time), and what each step is told of it.
#include <cstdint>

namespace satyrr::experiment {

// Harness time 0 on both agents' clocks (no stamp of the run is 0).
inline constexpr std::int64_t kChainOriginNs = 1'000'000'000;
// The HMI's loop period (hmi_agent's 1 kHz), as the time line's step and the pipeline's dt.
inline constexpr std::int64_t kHmiPeriodNs = 1'000'000;
inline constexpr double kHmiPeriodS = 0.001;

struct ChainTime {
  std::int64_t t_ns = 0;    // harness time since the start
  std::int64_t now_ns = 0;  // both agents' clocks: kChainOriginNs + t_ns
  bool armed = false;       // the robot has been teleoperated (the countdown started)
  double run_t_s = 0.0;     // run time: 0 at the start of the countdown (0 before)
};

}  // namespace satyrr::experiment
