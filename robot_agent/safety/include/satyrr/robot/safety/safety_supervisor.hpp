#pragma once
// The robot's safety supervisor: one state machine stepped once per 833 Hz loop step.
//
//   IDLE --ready & standstill (& operator enable, balance_start: operator_enable)--> BALANCING
//   BALANCING --fresh own command, near zero, operator checked in, arm--> TELEOPERATED
//   TELEOPERATED <--loss above, or latency above for its hold / both below for hold--> DEGRADED
//   (speed capped) TELEOPERATED|DEGRADED --stale, session ended, bad value, check-in lost-->
//   SAFE_STOP (ramp to 0, balancing) SAFE_STOP --standstill & fresh own command, near zero, arm-->
//   TELEOPERATED any --fault--> FAULTED (damped) --clear for hold--> IDLE any --fall--> FALLEN
//   (damped) --upright for hold--> IDLE any --e-stop latch--> ESTOPPED (controlled stop, lower,
//   then damped) --every latch reset--> BALANCING|IDLE
// Full table with thresholds: robot_agent/safety/SAFETY.md.
//
// A step: each value type that owns its state (latch, device health, link judge, control
// session, check-in watch, arm edge) gives its verdict, next_state() (state_table.hpp, pure)
// picks the transition, the transition's effects follow (control bound at arm, settle then cut
// begun at the e-stop), then the output.
//
// Pure: time comes in as SafetyInput::now_mono_ns; step() does no allocation, lock, I/O,
// log or throw. The e-stop latch is persisted by the caller outside the loop whenever
// SafetyOutput::latch_version changes (persistence::EstopLatchSaver).
#include <cstdint>

#include "satyrr/robot/safety/arm_edge.hpp"
#include "satyrr/robot/safety/checkin_watch.hpp"
#include "satyrr/robot/safety/control_session.hpp"
#include "satyrr/robot/safety/device_health.hpp"
#include "satyrr/robot/safety/estop_latch.hpp"
#include "satyrr/robot/safety/estop_settle.hpp"
#include "satyrr/robot/safety/hold_timer.hpp"
#include "satyrr/robot/safety/latch_keeper.hpp"
#include "satyrr/robot/safety/link_judge.hpp"
#include "satyrr/robot/safety/safety_config.hpp"
#include "satyrr/robot/safety/safety_io.hpp"
#include "satyrr/robot/safety/safety_state.hpp"
#include "satyrr/robot/safety/state_table.hpp"
#include "satyrr/robot/safety/supervisor_start.hpp"

namespace satyrr::robot::safety {

class SafetySupervisor {
 public:
  // `restored`: the latch loaded from the EstopLatchStore at setup. When latched, the
  // supervisor starts in ESTOPPED (kEstopRestored), motors damped. `store_corrupt`: the
  // store could not be read; the supervisor starts latched by both authorities
  // (kLatchStoreCorrupt) and reports a latch change so the store is rewritten.
  // Throws std::invalid_argument when cfg.validate() does.
  explicit SafetySupervisor(const SafetyConfig& cfg, EstopLatch restored = {},
                            bool store_corrupt = false);
  // The robot agent's start (supervisor_start(): latch store, run marker). Latched: starts
  // ESTOPPED with start.reason, motors damped.
  SafetySupervisor(const SafetyConfig& cfg, const SupervisorStart& start);

  void step(const SafetyInput& in, SafetyOutput& out) noexcept;

  SafetyState state() const noexcept { return state_; }
  SafetyReason reason() const noexcept { return reason_; }
  const SafetyConfig& config() const noexcept { return cfg_; }

 private:
  // The step's verdicts besides the table's own.
  struct StepView {
    CommandVerdict command;
    HealthVerdict health;
    bool checked_in = false;
    bool standstill = false;
  };
  Verdicts judge(const SafetyInput& in, StepView& view) noexcept;
  bool arm_possible(const SafetyInput& in, const StepView& view) const noexcept;
  bool store_refuses_arming(const SafetyInput& in) const noexcept;
  bool motors_balancing() const noexcept;
  void apply(const Transition& t, const SafetyInput& in, const StepView& view) noexcept;
  void fill_output(const SafetyInput& in, const StepView& view, SafetyOutput& out) const noexcept;

  SafetyConfig cfg_;
  SafetyState state_ = SafetyState::kIdle;
  SafetyReason reason_ = SafetyReason::kStartup;
  LatchKeeper latch_;
  ControlSession control_;
  CheckinWatch checkin_;
  ArmEdge arm_;
  LinkJudge link_;
  DeviceHealth health_;
  EstopSettle settle_;
  HoldTimer clear_hold_;  // FALLEN / FAULTED: the cause gone for its hold
  std::uint64_t transitions_ = 0;
  std::uint64_t refused_enables_ = 0;
};

}  // namespace satyrr::robot::safety
