// FROZEN REFERENCE (tests only), see reference_supervisor.hpp.
#include <cmath>
#include <limits>

#include "reference_supervisor_detail.hpp"

// The state machine's step and its output; the parts it calls are in supervisor_control.cpp,
// supervisor_health.cpp and supervisor_arming.cpp.
namespace satyrr::robot::safety_reference {
using namespace supervisor_detail;

SupervisorStart reference_supervisor_start(EstopLatch restored, bool store_corrupt) noexcept {
  SupervisorStart s;
  if (store_corrupt) {
    s.latch = EstopLatch{true, true};
    s.reason = SafetyReason::kLatchStoreCorrupt;
    s.rewrite_store = true;
  } else {
    s.latch = restored;
    if (restored.latched()) s.reason = SafetyReason::kEstopRestored;
  }
  return s;
}

SafetySupervisor::SafetySupervisor(const SafetyConfig& cfg, EstopLatch restored, bool store_corrupt)
    : SafetySupervisor(cfg, reference_supervisor_start(restored, store_corrupt)) {}

SafetySupervisor::SafetySupervisor(const SafetyConfig& cfg, const SupervisorStart& start)
    : cfg_(cfg), latch_(start.latch) {
  cfg_.validate();
  if (start.rewrite_store)
    latch_version_ = 1;  // differs from anything saved: the caller rewrites the store
  if (latch_.latched()) {
    state_ = SafetyState::kEstopped;
    reason_ = start.reason == SafetyReason::kStartup ? SafetyReason::kEstopRestored : start.reason;
  }
}

void SafetySupervisor::enter(SafetyState s, SafetyReason why, std::int64_t now_ns) noexcept {
  if (s == state_) return;
  if (s == SafetyState::kEstopped) estop_entered_ns_ = now_ns;
  state_ = s;
  reason_ = why;
  recover_since_ns_ = -1;
  clear_since_ns_ = -1;
  ++counters_.transitions;
}

void SafetySupervisor::step(const SafetyInput& in, SafetyOutput& out) noexcept {
  const std::int64_t now = in.now_mono_ns;
  update_latch(in);
  update_latency(in);
  CommandView v;
  update_control(in, v);
  update_checkin(in);
  std::uint32_t flags = 0;
  const SafetyReason fault = device_fault(in, flags);
  const bool possible = arm_possible(in, v);
  const bool arm = arm_triggered(in, v, possible);
  const bool standstill =
      std::fabs(in.controller.measured_forward_speed_mps) < cfg_.standstill_speed_mps;
  const bool ready = in.controller.ready;
  const bool fallen = in.controller.fallen;
  const bool was_active = active_;
  enabled_this_step_ = false;

  if (latch_.latched() || in.estop.shutdown) {
    if (state_ != SafetyState::kEstopped) {
      const bool hmi = latch_.hmi && !in.estop.local_estop && !in.estop.shutdown;
      enter(SafetyState::kEstopped, hmi ? SafetyReason::kEstopHmi : SafetyReason::kEstopLocal, now);
      active_ = was_active;  // a controlled stop only if the motors were balancing
      lowering_ = false;
    }
    // Settle then cut: controlled stop at the e-stop profile, then (at standstill) lower the
    // body, then damp once it settled low; damp after estop_max_stop_s regardless, and at
    // once on a fault or fall (balancing is then impossible).
    // Stopped = the ramp is done and the robot stands still (the wheel speed alone dips
    // through zero while the body still leans back).
    const bool ramp_done =
        std::fabs(in.controller.reference_forward_speed_mps) < cfg_.standstill_speed_mps &&
        std::fabs(in.controller.reference_forward_accel_mps2) < kRampDoneAccelMps2;
    if (active_ && standstill && ramp_done) lowering_ = true;
    if (active_ && ((lowering_ && standstill && in.controller.height_settled) ||
                    fault != SafetyReason::kNone || fallen || !ready ||
                    elapsed_s(now, estop_entered_ns_) >= cfg_.estop_max_stop_s))
      active_ = false;
  } else if (state_ == SafetyState::kEstopped) {
    const bool keep = active_ && ready && fault == SafetyReason::kNone && !fallen;
    enter(keep ? SafetyState::kBalancing : SafetyState::kIdle, SafetyReason::kEstopReset, now);
  } else if (fault != SafetyReason::kNone && state_ != SafetyState::kFaulted) {
    enter(SafetyState::kFaulted, fault, now);
  } else if (fallen && state_ != SafetyState::kFallen && state_ != SafetyState::kFaulted) {
    enter(SafetyState::kFallen, SafetyReason::kFallDetected, now);
  } else if (!ready && is_active_state(state_)) {
    enter(SafetyState::kFaulted, SafetyReason::kControllerLost, now);
  } else {
    SafetyReason why = SafetyReason::kNone;
    switch (state_) {
      case SafetyState::kIdle: {
        if (balance_start_allowed(in, ready && standstill && !fallen)) {
          enter(SafetyState::kBalancing,
                cfg_.balance_start == BalanceStart::kAutomatic ? SafetyReason::kControllerReady
                                                               : SafetyReason::kOperatorEnable,
                now);
        }
        break;
      }
      case SafetyState::kBalancing:
      case SafetyState::kSafeStop:
        if (arm) {
          controller_session_ = in.command.session_id;
          controller_writer_ = in.command.writer;  // bound to the writer that armed it
          controller_last_rx_ns_ = v.rx_ns;
          if (link_bad(in.link, why))
            enter(SafetyState::kDegraded, why, now);
          else
            enter(SafetyState::kTeleoperated, SafetyReason::kArmed, now);
        }
        break;
      case SafetyState::kTeleoperated:
      case SafetyState::kDegraded: {
        SafetyReason stop = SafetyReason::kNone;
        if (session_ended_event_)
          stop = SafetyReason::kSessionEnded;
        else if (session_timeout_event_)
          stop = SafetyReason::kSessionTimedOut;
        else if (elapsed_s(now, controller_last_rx_ns_) > cfg_.command_stale_s)
          stop = SafetyReason::kCommandStale;
        else if (v.own && v.value_status != SafetyReason::kNone)
          stop = v.value_status;
        else if (!checked_in(now))
          stop = SafetyReason::kOperatorCheckinLost;
        if (stop != SafetyReason::kNone) {
          enter(SafetyState::kSafeStop, stop, now);
        } else if (link_bad(in.link, why)) {
          recover_since_ns_ = -1;
          if (state_ == SafetyState::kTeleoperated) enter(SafetyState::kDegraded, why, now);
        } else if (state_ == SafetyState::kDegraded &&
                   held_for(link_good(in.link), now, recover_since_ns_, cfg_.recover_hold_s)) {
          enter(SafetyState::kTeleoperated, SafetyReason::kLinkRecovered, now);
        }
        break;
      }
      case SafetyState::kFallen:
        if (held_for(!fallen, now, clear_since_ns_, cfg_.upright_hold_s))
          enter(SafetyState::kIdle, SafetyReason::kFallCleared, now);
        break;
      case SafetyState::kFaulted:
        if (held_for(fault == SafetyReason::kNone, now, clear_since_ns_, cfg_.fault_clear_hold_s))
          enter(SafetyState::kIdle, SafetyReason::kFaultCleared, now);
        break;
      case SafetyState::kEstopped:
        break;
    }
  }
  if (in.op.enable && !enabled_this_step_ && cfg_.balance_start == BalanceStart::kOperatorEnable)
    ++counters_.refused_enables;
  if (state_ != SafetyState::kEstopped) active_ = is_active_state(state_);
  fill_output(in, v, flags, out);
  saved_step_version_ = latch_version_;
}

void SafetySupervisor::fill_output(const SafetyInput& in, const CommandView& v, std::uint32_t flags,
                                   SafetyOutput& out) const noexcept {
  out.state = state_;
  out.reason = reason_;
  out.motor_mode = active_ ? MotorMode::kBalancing : MotorMode::kDamped;
  const bool driving = is_driving_state(state_);
  out.commands_drive = driving && v.own && v.fresh && v.value_status == SafetyReason::kNone &&
                       in.command.session_id == controller_session_;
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
  else if (!checked_in(in.now_mono_ns))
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
  out.standstill = std::fabs(in.controller.measured_forward_speed_mps) < cfg_.standstill_speed_mps;
  out.lower_body = state_ == SafetyState::kEstopped && active_ && lowering_;
  out.controller_session_id = controller_session_;
  out.control = {controller_session_, controller_session_ != 0 ? controller_writer_ : WriterId{}};
  out.latch = latch_;
  out.latch_changed = latch_version_ != saved_step_version_;
  out.latch_version = latch_version_;
  out.fault_flags = flags;
  out.counters = counters_;
}

}  // namespace satyrr::robot::safety_reference
