#pragma once
// The link's quality as the supervisor judges it, with hysteresis: bad (loss above
// degrade_loss_percent, or the p99 latency above degrade_latency_p99_ms continuously for
// degrade_latency_hold_s, timed in every state) and recovered (loss valid and below
// recover_loss_percent, latency below recover_latency_p99_ms or not measured, continuously for
// recover_hold_s while DEGRADED). SAFETY.md "Latency judgement". Pure.
#include <cstdint>

#include "satyrr/robot/safety/hold_timer.hpp"
#include "satyrr/robot/safety/safety_config.hpp"
#include "satyrr/robot/safety/safety_io.hpp"

namespace satyrr::robot::safety {

class LinkJudge {
 public:
  // Once per step: kLinkLossHigh, kLatencyHigh (held) or kNone.
  SafetyReason update(const LinkInput& l, std::int64_t now_ns, const SafetyConfig& cfg) noexcept;
  // Good for recover_hold_s; `timing` false (not DEGRADED) restarts the hold.
  bool recovered(const LinkInput& l, std::int64_t now_ns, bool timing,
                 const SafetyConfig& cfg) noexcept;
  // Any transition restarts the recovery hold.
  void restart_recovery() noexcept { recover_.restart(); }

 private:
  HoldTimer latency_high_;
  HoldTimer recover_;
};

}  // namespace satyrr::robot::safety
