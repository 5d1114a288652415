#pragma once
// Configuration of the link monitor (one per agent), the `link:` section (parsed by
// satyrr::link_config, satyrr/link/link_monitor_config_yaml.hpp).
//
//   link:
//     window_s: 2.0              # sliding window of the histograms and the window loss
//     sub_windows: 8             # the window advances in steps of window_s / sub_windows
//     clocks_synchronised: false # true: one-way latency = receive - send stamps directly
//     replay_window: 1024        # seq numbers behind the newest that count as reordered
//                                # (power of two); older ones are replays
//     session_silence_s: 0.5     # another session replaces the current one only after
//                                # the current one has been silent this long (0: never;
//                                # then only StreamMonitor::request_session switches)
//     publish_period_s: 0.1      # how often the owning threads recompute histogram summaries
//     latency_min_samples: 100   # the window's one-way and RTT summaries are valid only with
//                                # at least this many samples (a p99 of fewer than 100 is
//                                # just the maximum); the robot's supervisor judges that p99
//     offset_filter_samples: 64  # clock offset = offset of the min-RTT echo among the last N
//     seq_rate_hz: 1100          # sequence plausibility: a new seq may advance over the highest
//     seq_margin: 200            # by seq_margin + seq_rate_hz * (time since the highest arrived);
//                                # a bigger jump is counted (implausible_seq) and not used. The
//                                # rate bounds the sender's (1 kHz HMI, 833 Hz robot) with 10 %
//                                # to spare; the margin covers a highest that arrived late (0.2 s
//                                # of queueing at 1 kHz)
#include <cstdint>

namespace satyrr::link {

struct LinkMonitorConfig {
  double window_s = 2.0;
  int sub_windows = 8;
  bool clocks_synchronised = false;
  std::uint32_t replay_window = 1024;
  double session_silence_s = 0.5;
  double publish_period_s = 0.1;
  int offset_filter_samples = 64;
  int latency_min_samples = 100;
  double seq_rate_hz = 1100.0;
  std::uint32_t seq_margin = 200;

  static constexpr int kMaxSubWindows = 64;
  static constexpr int kMaxOffsetFilterSamples = 1024;
  static constexpr int kMaxLatencyMinSamples = 1'000'000;
  static constexpr std::uint32_t kMaxReplayWindow = 1U << 16;
  static constexpr double kMaxSeqRateHz = 1e6;
  static constexpr std::uint32_t kMaxSeqMargin = 1U << 30;

  std::int64_t window_ns() const { return static_cast<std::int64_t>(window_s * 1e9); }
  std::int64_t publish_period_ns() const { return static_cast<std::int64_t>(publish_period_s * 1e9); }
  std::int64_t session_silence_ns() const { return static_cast<std::int64_t>(session_silence_s * 1e9); }

  // window_s > 0, 1 <= sub_windows <= 64, replay_window a power of two in [64, 65536],
  // publish_period_s in (0, window_s], ...: throws std::invalid_argument naming the field.
  void validate() const;
};

}  // namespace satyrr::link
