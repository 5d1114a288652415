#include "satyrr/robot/safety/safety_supervisor.hpp"

#include <cmath>
#include <limits>

#include "satyrr/robot/safety/command_check.hpp"

// The step: verdicts (judge), the table (next_state, state_table.cpp), the transition's
// effects (apply), the output.
namespace satyrr::robot::safety {

SafetySupervisor::SafetySupervisor(const SafetyConfig& cfg, EstopLatch restored, bool store_corrupt)
    : SafetySupervisor(cfg, supervisor_start(restored, store_corrupt)) {}

SafetySupervisor::SafetySupervisor(const SafetyConfig& cfg, const SupervisorStart& start)
    : cfg_(cfg), latch_(start) {
  cfg_.validate();
  if (latch_.latched()) {
    state_ = SafetyState::kEstopped;
    reason_ = start.reason == SafetyReason::kStartup ? SafetyReason::kEstopRestored : start.reason;
  }
}

bool SafetySupervisor::motors_balancing() const noexcept {
  return state_ == SafetyState::kEstopped ? settle_.balancing() : is_active_state(state_);
}

bool SafetySupervisor::store_refuses_arming(const SafetyInput& in) const noexcept {
  return cfg_.latch_store_required && in.store.latch_save_failed;
}

// From BALANCING or SAFE_STOP only, every condition in the same step (SAFETY.md "Arming").
bool SafetySupervisor::arm_possible(const SafetyInput& in, const StepView& view) const noexcept {
  const bool from_stop = state_ == SafetyState::kBalancing || state_ == SafetyState::kSafeStop;
  const CommandVerdict& c = view.command;
  return from_stop && !in.peers.no_compatible_hmi && !store_refuses_arming(in) && view.checked_in &&
         c.own && c.fresh && c.value_status == SafetyReason::kNone &&
         command_near_zero(in.command, cfg_.arm) && view.standstill;
}

Verdicts SafetySupervisor::judge(const SafetyInput& in, StepView& view) noexcept {
  const std::int64_t now = in.now_mono_ns;
  latch_.update(in.estop);
  Verdicts v;
  v.link_bad = link_.update(in.link, now, cfg_);
  view.command = control_.update(in, cfg_);
  // The check-ins that count: the controlling session's or (nobody controls) the session
  // whose command the loop sees, the one that may arm.
  const std::uint64_t checkin_session = control_.session() != 0
                                            ? control_.session()
                                            : (in.command.present ? in.command.session_id : 0);
  checkin_.update(checkin_session, in.op);
  view.health = health_.update(in.devices, in.controller.fallen, now, cfg_);
  view.checked_in = checkin_.checked_in(now, cfg_.operator_checkin_timeout_s);
  view.standstill = std::fabs(in.controller.measured_forward_speed_mps) < cfg_.standstill_speed_mps;
  v.arm = arm_.update(in.command, view.command, arm_possible(in, view), now, cfg_.arm);

  v.fallen = in.controller.fallen;
  v.controller_ready = in.controller.ready;
  v.fault = view.health.fault;
  if (latch_.latched() || in.estop.shutdown) {
    const bool hmi = latch_.latch().hmi && !in.estop.local_estop && !in.estop.shutdown;
    v.estop = hmi ? SafetyReason::kEstopHmi : SafetyReason::kEstopLocal;
  }
  v.keep_balancing =
      settle_.balancing() && v.controller_ready && v.fault == SafetyReason::kNone && !v.fallen;
  // automatic: whenever the controller can balance; operator_enable: only in the step of an
  // operator enable (an enable that does not start balancing is refused, not remembered).
  const bool automatic = cfg_.balance_start == BalanceStart::kAutomatic;
  if ((automatic || in.op.enable) && v.controller_ready && view.standstill && !v.fallen)
    v.balance_start = automatic ? SafetyReason::kControllerReady : SafetyReason::kOperatorEnable;
  // The driving states' stop reasons, in this order (SAFETY.md "State diagram").
  const CommandVerdict& c = view.command;
  if (c.session_ended)
    v.stop = SafetyReason::kSessionEnded;
  else if (c.session_timed_out)
    v.stop = SafetyReason::kSessionTimedOut;
  else if (control_.stale(now, cfg_))
    v.stop = SafetyReason::kCommandStale;
  else if (c.own && c.value_status != SafetyReason::kNone)
    v.stop = c.value_status;
  else if (!view.checked_in)
    v.stop = SafetyReason::kOperatorCheckinLost;
  v.link_recovered = link_.recovered(in.link, now, state_ == SafetyState::kDegraded, cfg_);
  v.fall_cleared =
      state_ == SafetyState::kFallen && clear_hold_.held(!v.fallen, now, cfg_.upright_hold_s);
  v.fault_cleared = state_ == SafetyState::kFaulted &&
                    clear_hold_.held(v.fault == SafetyReason::kNone, now, cfg_.fault_clear_hold_s);
  return v;
}

void SafetySupervisor::apply(const Transition& t, const SafetyInput& in,
                             const StepView& view) noexcept {
  if (!t.changed()) return;
  const std::int64_t now = in.now_mono_ns;
  if (t.to == SafetyState::kEstopped)
    settle_.begin(motors_balancing(), now);  // a controlled stop only if balancing
  const bool from_stop = state_ == SafetyState::kBalancing || state_ == SafetyState::kSafeStop;
  if (from_stop && is_driving_state(t.to)) control_.bind(in.command, view.command.rx_ns);  // armed
  state_ = t.to;
  reason_ = t.reason;
  ++transitions_;
  link_.restart_recovery();
  clear_hold_.restart();
}

void SafetySupervisor::step(const SafetyInput& in, SafetyOutput& out) noexcept {
  StepView view;
  const Verdicts v = judge(in, view);
  const SafetyState before = state_;
  apply(next_state(state_, v), in, view);
  if (state_ == SafetyState::kEstopped && v.estop != SafetyReason::kNone) {
    const ControllerInput& c = in.controller;
    SettleInput s;
    s.now_ns = in.now_mono_ns;
    s.standstill = view.standstill;
    s.ramp_done = std::fabs(c.reference_forward_speed_mps) < cfg_.standstill_speed_mps &&
                  std::fabs(c.reference_forward_accel_mps2) < kRampDoneAccelMps2;
    s.height_settled = c.height_settled;
    s.fault = v.fault != SafetyReason::kNone;
    s.fallen = v.fallen;
    s.ready = v.controller_ready;
    settle_.step(s, cfg_);
  }
  const bool started = before == SafetyState::kIdle && state_ == SafetyState::kBalancing;
  if (in.op.enable && !started && cfg_.balance_start == BalanceStart::kOperatorEnable)
    ++refused_enables_;
  fill_output(in, view, out);
  latch_.reported();
}

void SafetySupervisor::fill_output(const SafetyInput& in, const StepView& view,
                                   SafetyOutput& out) const noexcept {
  const CommandVerdict& v = view.command;
  out.state = state_;
  out.reason = reason_;
  out.motor_mode = motors_balancing() ? MotorMode::kBalancing : MotorMode::kDamped;
  const bool driving = is_driving_state(state_);
  out.commands_drive = driving && v.own && v.fresh && v.value_status == SafetyReason::kNone &&
                       in.command.session_id == control_.session();
  if (out.commands_drive)
    out.command_status = SafetyReason::kNone;
  else if (in.peers.no_compatible_hmi && !driving)
    out.command_status = SafetyReason::kNoCompatibleHmi;
  else if (store_refuses_arming(in) && !driving)
    out.command_status = SafetyReason::kLatchSaveFailed;
  else if (!v.present)
    out.command_status = SafetyReason::kNoCommand;
  else if (v.foreign)
    out.command_status = SafetyReason::kForeignSession;
  else if (v.value_status != SafetyReason::kNone)
    out.command_status = v.value_status;
  else if (!v.fresh)
    out.command_status = SafetyReason::kCommandStale;
  else if (state_ == SafetyState::kIdle && cfg_.balance_start == BalanceStart::kOperatorEnable)
    out.command_status = SafetyReason::kNotEnabled;
  else if (!view.checked_in)
    out.command_status = SafetyReason::kOperatorCheckinLost;
  else
    out.command_status = SafetyReason::kNotArmed;
  out.speed_cap_mps = state_ == SafetyState::kTeleoperated ? std::numeric_limits<double>::infinity()
                      : state_ == SafetyState::kDegraded   ? cfg_.degraded_speed_cap_mps
                                                           : 0.0;
  out.ramp_to_zero = !driving;
  const bool estop = state_ == SafetyState::kEstopped;
  out.ramp_decel_mps2 = estop ? cfg_.estop_decel_mps2 : cfg_.safe_stop_decel_mps2;
  out.ramp_jerk_mps3 = estop ? cfg_.estop_jerk_mps3 : cfg_.safe_stop_jerk_mps3;
  out.standstill = view.standstill;
  out.lower_body = estop && settle_.lowering();
  out.controller_session_id = control_.session();
  out.control = control_.binding();
  out.latch = latch_.latch();
  out.latch_changed = latch_.changed();
  out.latch_version = latch_.version();
  out.fault_flags = view.health.flags;
  out.counters.transitions = transitions_;
  out.counters.rejected_foreign_commands = control_.rejected_foreign();
  out.counters.rejected_foreign_writer = control_.rejected_foreign_writer();
  out.counters.invalid_commands = control_.invalid();
  out.counters.refused_estop_resets = latch_.refused_resets();
  out.counters.refused_enables = refused_enables_;
}

}  // namespace satyrr::robot::safety
