#pragma once
// Configuration of the link monitor (one per agent), the `link:` section (parsed by
// satyrr::link_config, satyrr/link/link_monitor_config_yaml.hpp).
//
// Each key is written once, in the field table below (key, member, range, why;
// satyrr/common/config_fields.hpp); the member initialisers are the defaults.
#include <cstdint>

#include "satyrr/common/config_fields.hpp"
#include "satyrr/common/range.hpp"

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
  std::int64_t publish_period_ns() const {
    return static_cast<std::int64_t>(publish_period_s * 1e9);
  }
  std::int64_t session_silence_ns() const {
    return static_cast<std::int64_t>(session_silence_s * 1e9);
  }

  // window_s > 0, 1 <= sub_windows <= 64, replay_window a power of two in [64, 65536],
  // publish_period_s in (0, window_s], ...: throws std::invalid_argument naming the field.
  void validate() const;
};

template <class V, fields::Of<LinkMonitorConfig> C>
void visit_fields(V& v, C& c) {
  using L = LinkMonitorConfig;
  v.number("window_s", c.window_s, Range{0.0, 3600.0, false, true},
           "sliding window of the histograms and the window loss");
  v.integer("sub_windows", c.sub_windows, 1, L::kMaxSubWindows,
            "the window advances in steps of window_s / sub_windows");
  v.boolean("clocks_synchronised", c.clocks_synchronised,
            "true: one-way latency = receive - send stamps directly");
  v.integer("replay_window", c.replay_window, 64, L::kMaxReplayWindow,
            "seq numbers behind the newest that count as reordered (power of two); older ones "
            "are replays");
  v.number("session_silence_s", c.session_silence_s, Range::closed(0.0, 3600.0),
           "another session replaces the current one only after it was silent this long (0: "
           "never; then only StreamMonitor::request_session switches)");
  v.number("publish_period_s", c.publish_period_s, Range{0.0, 3600.0, false, true},
           "how often the owning threads recompute histogram summaries");
  v.integer("offset_filter_samples", c.offset_filter_samples, 1, L::kMaxOffsetFilterSamples,
            "clock offset = offset of the min-RTT echo among the last N");
  v.integer("latency_min_samples", c.latency_min_samples, 1, L::kMaxLatencyMinSamples,
            "the window's one-way and RTT summaries are valid only with this many samples (a "
            "p99 of fewer than 100 is just the maximum); the supervisor judges that p99");
  v.number("seq_rate_hz", c.seq_rate_hz, Range{0.0, L::kMaxSeqRateHz, false, true},
           "sequence plausibility: a new seq may advance over the highest by seq_margin + "
           "seq_rate_hz x (time since the highest arrived); the sender's rate with 10 % to spare");
  v.integer("seq_margin", c.seq_margin, 1, L::kMaxSeqMargin,
            "covers a highest that arrived late (0.2 s of queueing at 1 kHz); a bigger jump is "
            "counted (implausible_seq) and not used");
}
// replay_window a power of two, publish_period_s within window_s.
void check_rules(const LinkMonitorConfig& c, const fields::RuleCheck& r);

}  // namespace satyrr::link
