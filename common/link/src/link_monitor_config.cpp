#include "satyrr/link/link_monitor_config.hpp"

#include <bit>
#include <string>

#include "satyrr/common/field_check.hpp"

namespace satyrr::link {

void LinkMonitorConfig::validate() const {
  const FieldCheck f("link");
  f.range("window_s", window_s, Range{0.0, 3600.0, false, true});
  f.range("sub_windows", std::int64_t{sub_windows}, 1, kMaxSubWindows);
  f.range("replay_window", std::int64_t{replay_window}, 64, kMaxReplayWindow);
  f.require(std::has_single_bit(replay_window), "replay_window",
            "must be a power of two (got " + std::to_string(replay_window) + ")");
  f.range("session_silence_s", session_silence_s, Range::closed(0.0, 3600.0));
  f.range("publish_period_s", publish_period_s, Range{0.0, 3600.0, false, true});
  f.require(publish_period_s <= window_s, "publish_period_s",
            "must not exceed window_s (" + std::to_string(window_s) + " s)");
  f.range("offset_filter_samples", std::int64_t{offset_filter_samples}, 1, kMaxOffsetFilterSamples);
  f.range("latency_min_samples", std::int64_t{latency_min_samples}, 1, kMaxLatencyMinSamples);
  f.range("seq_rate_hz", seq_rate_hz, Range{0.0, kMaxSeqRateHz, false, true});
  f.range("seq_margin", std::int64_t{seq_margin}, 1, kMaxSeqMargin);
}

}  // namespace satyrr::link
