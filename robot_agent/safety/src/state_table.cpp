#include "satyrr/robot/safety/state_table.hpp"

namespace satyrr::robot::safety {
namespace {

constexpr Transition go(SafetyState to, SafetyReason why) noexcept { return {to, why}; }
constexpr Transition stay(SafetyState s) noexcept { return {s, SafetyReason::kNone}; }

}  // namespace

// Rows in SAFETY.md's order (its rank column): the first that matches decides.
Transition next_state(SafetyState s, const Verdicts& v) noexcept {
  using S = SafetyState;
  using R = SafetyReason;
  if (v.estop != R::kNone) return s == S::kEstopped ? stay(s) : go(S::kEstopped, v.estop);  // 1, 2
  if (s == S::kEstopped)
    return go(v.keep_balancing ? S::kBalancing : S::kIdle, R::kEstopReset);      // 3, 4
  if (v.fault != R::kNone && s != S::kFaulted) return go(S::kFaulted, v.fault);  // 5
  if (v.fallen && s != S::kFallen && s != S::kFaulted)
    return go(S::kFallen, R::kFallDetected);                                                  // 6
  if (!v.controller_ready && is_active_state(s)) return go(S::kFaulted, R::kControllerLost);  // 7
  switch (s) {
    case S::kIdle:
      if (v.balance_start != R::kNone) return go(S::kBalancing, v.balance_start);  // 8
      break;
    case S::kBalancing:
    case S::kSafeStop:
      if (v.arm && v.link_bad != R::kNone) return go(S::kDegraded, v.link_bad);  // 9
      if (v.arm) return go(S::kTeleoperated, R::kArmed);                         // 10
      break;
    case S::kTeleoperated:
      if (v.stop != R::kNone) return go(S::kSafeStop, v.stop);          // 11
      if (v.link_bad != R::kNone) return go(S::kDegraded, v.link_bad);  // 12
      break;
    case S::kDegraded:
      if (v.stop != R::kNone) return go(S::kSafeStop, v.stop);  // 11
      if (v.link_recovered && v.link_bad == R::kNone)
        return go(S::kTeleoperated, R::kLinkRecovered);  // 13
      break;
    case S::kFallen:
      if (v.fall_cleared) return go(S::kIdle, R::kFallCleared);  // 14
      break;
    case S::kFaulted:
      if (v.fault_cleared) return go(S::kIdle, R::kFaultCleared);  // 15
      break;
    case S::kEstopped:
      break;
  }
  return stay(s);
}

}  // namespace satyrr::robot::safety
