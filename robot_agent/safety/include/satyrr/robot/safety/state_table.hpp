#pragma once
// The supervisor's transition table: pure, a function of the state and the step's verdicts
// only. The table it implements is SAFETY.md's "Transition table" (machine-readable; checked
// case by case by tests/safety/state_table_test.cpp, which reads it from the source tree).
// The verdicts come from the value types that own the timers and the edge detectors
// (LatchKeeper, DeviceHealth, LinkJudge, ControlSession, CheckinWatch, ArmEdge, EstopSettle).
#include "satyrr/robot/safety/safety_state.hpp"

namespace satyrr::robot::safety {

struct Verdicts {
  SafetyReason estop = SafetyReason::kNone;  // latched or shutting down: kEstopHmi / kEstopLocal
  bool keep_balancing = false;  // an e-stop reset: motors still balancing, ready, no fault/fall
  SafetyReason fault = SafetyReason::kNone;  // a device fault, in priority order (DeviceHealth)
  bool fallen = false;
  bool controller_ready = false;
  SafetyReason balance_start =
      SafetyReason::kNone;  // IDLE may balance: kControllerReady / kOperatorEnable
  bool arm = false;         // ArmEdge, every arming condition held
  SafetyReason link_bad = SafetyReason::kNone;  // kLinkLossHigh / kLatencyHigh (LinkJudge)
  SafetyReason stop = SafetyReason::kNone;      // why commands cannot drive on (driving states)
  bool link_recovered = false;                  // good for recover_hold_s (DEGRADED)
  bool fall_cleared = false;                    // upright for upright_hold_s (FALLEN)
  bool fault_cleared = false;                   // no fault for fault_clear_hold_s (FAULTED)
};

struct Transition {
  SafetyState to = SafetyState::kIdle;
  SafetyReason reason = SafetyReason::kNone;  // kNone: no transition (`to` is the state)
  bool changed() const noexcept { return reason != SafetyReason::kNone; }
};

Transition next_state(SafetyState state, const Verdicts& v) noexcept;

// Motors balancing in this state (ESTOPPED: decided by its settle then cut, EstopSettle).
constexpr bool is_active_state(SafetyState s) noexcept {
  return s == SafetyState::kBalancing || s == SafetyState::kTeleoperated ||
         s == SafetyState::kDegraded || s == SafetyState::kSafeStop;
}

// Commands may drive in this state.
constexpr bool is_driving_state(SafetyState s) noexcept {
  return s == SafetyState::kTeleoperated || s == SafetyState::kDegraded;
}

}  // namespace satyrr::robot::safety
