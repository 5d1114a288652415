#include "satyrr/link/link_monitor_config_yaml.hpp"

#include <bit>
#include <string>

namespace satyrr::link {

LinkMonitorConfig parse_link_monitor_config(config::ConfigSection s) {
  using config::Range;
  LinkMonitorConfig c;
  c.window_s = s.number("window_s", c.window_s, Range{0.0, 3600.0, false, true});
  c.sub_windows = static_cast<int>(
      s.integer("sub_windows", c.sub_windows, 1, LinkMonitorConfig::kMaxSubWindows));
  c.clocks_synchronised = s.boolean("clocks_synchronised", c.clocks_synchronised);
  const auto replay = s.integer("replay_window", c.replay_window, 64, LinkMonitorConfig::kMaxReplayWindow);
  if (!std::has_single_bit(static_cast<std::uint64_t>(replay))) {
    s.fail("replay_window", "must be a power of two (got " + std::to_string(replay) + ")");
  }
  c.replay_window = static_cast<std::uint32_t>(replay);
  c.session_silence_s = s.number("session_silence_s", c.session_silence_s, Range::closed(0.0, 3600.0));
  c.publish_period_s = s.number("publish_period_s", c.publish_period_s, Range{0.0, 3600.0, false, true});
  if (c.publish_period_s > c.window_s) {
    s.fail("publish_period_s", "must not exceed window_s (" + std::to_string(c.window_s) + " s)");
  }
  c.offset_filter_samples = static_cast<int>(s.integer(
      "offset_filter_samples", c.offset_filter_samples, 1, LinkMonitorConfig::kMaxOffsetFilterSamples));
  c.latency_min_samples = static_cast<int>(
      s.integer("latency_min_samples", c.latency_min_samples, 1, LinkMonitorConfig::kMaxLatencyMinSamples));
  c.seq_rate_hz = s.number("seq_rate_hz", c.seq_rate_hz, Range{0.0, LinkMonitorConfig::kMaxSeqRateHz, false, true});
  c.seq_margin = static_cast<std::uint32_t>(s.integer("seq_margin", c.seq_margin, 1, LinkMonitorConfig::kMaxSeqMargin));
  s.finish();
  return config::validated(s, c);
}

}  // namespace satyrr::link
