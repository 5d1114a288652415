#include "satyrr/robot/safety/link_judge.hpp"

#include <cmath>

namespace satyrr::robot::safety {

// One stall (a burst of late samples) lifts the window's p99 for at most the window's length,
// a link whose latency has really grown keeps it up: hence the hold.
SafetyReason LinkJudge::update(const LinkInput& l, std::int64_t now_ns,
                               const SafetyConfig& cfg) noexcept {
  const bool high = l.latency_valid && std::isfinite(l.latency_p99_ms) &&
                    l.latency_p99_ms > cfg.degrade_latency_p99_ms;
  const bool latency_held = latency_high_.held(high, now_ns, cfg.degrade_latency_hold_s);
  if (l.loss_valid && std::isfinite(l.loss_percent_window) &&
      l.loss_percent_window > cfg.degrade_loss_percent)
    return SafetyReason::kLinkLossHigh;
  if (latency_held) return SafetyReason::kLatencyHigh;
  return SafetyReason::kNone;
}

// Recovery needs positive evidence on loss (always measurable on the robot); latency must be
// below its threshold when it is measured at all.
bool LinkJudge::recovered(const LinkInput& l, std::int64_t now_ns, bool timing,
                          const SafetyConfig& cfg) noexcept {
  const bool loss_ok = l.loss_valid && l.loss_percent_window < cfg.recover_loss_percent;
  const bool lat_measured = l.latency_valid && std::isfinite(l.latency_p99_ms);
  const bool good = loss_ok && (!lat_measured || l.latency_p99_ms < cfg.recover_latency_p99_ms);
  if (!timing) {
    recover_.restart();
    return false;
  }
  return recover_.held(good, now_ns, cfg.recover_hold_s);
}

}  // namespace satyrr::robot::safety
