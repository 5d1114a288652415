#include "satyrr/robot/safety/safety_supervisor.hpp"

#include <cmath>
#include <limits>

#include "satyrr/robot/safety/command_check.hpp"
#include "satyrr/robot/safety/device_fault_flags.hpp"

namespace satyrr::robot::safety {
namespace {

double elapsed_s(std::int64_t now_ns, std::int64_t since_ns) noexcept {
  return static_cast<double>(now_ns - since_ns) * 1e-9;
}

// Starts (or keeps) a timer while `cond` holds; returns true once it held for hold_s.
bool held_for(bool cond, std::int64_t now_ns, std::int64_t& since_ns, double hold_s) noexcept {
  if (!cond) {
    since_ns = -1;
    return false;
  }
  if (since_ns < 0) since_ns = now_ns;
  return elapsed_s(now_ns, since_ns) >= hold_s;
}

// The stop ramp counts as done once its deceleration is below this (and its speed below
// standstill): a wheel speed that dips through zero mid-ramp is not a stop.
constexpr double kRampDoneAccelMps2 = 0.1;

bool is_active_state(SafetyState s) noexcept {
  return s == SafetyState::kBalancing || s == SafetyState::kTeleoperated ||
         s == SafetyState::kDegraded || s == SafetyState::kSafeStop;
}

bool is_driving_state(SafetyState s) noexcept {
  return s == SafetyState::kTeleoperated || s == SafetyState::kDegraded;
}

}  // namespace

struct SafetySupervisor::CommandView {
  bool present = false;
  bool fresh = false;    // age within command_stale_s
  bool own = false;      // nobody holds control, or this session does
  bool foreign = false;  // another session holds control
  bool foreign_writer = false;  // the controlling session's id from another writer
  SafetyReason value_status = SafetyReason::kNone;
  std::int64_t rx_ns = 0;
};

SupervisorStart supervisor_start(EstopLatch restored, bool store_corrupt) noexcept {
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
    : SafetySupervisor(cfg, supervisor_start(restored, store_corrupt)) {}

SafetySupervisor::SafetySupervisor(const SafetyConfig& cfg, const SupervisorStart& start)
    : cfg_(cfg), latch_(start.latch) {
  cfg_.validate();
  if (start.rewrite_store) latch_version_ = 1;  // differs from anything saved: the caller rewrites the store
  if (latch_.latched()) {
    state_ = SafetyState::kEstopped;
    reason_ = start.reason == SafetyReason::kStartup ? SafetyReason::kEstopRestored : start.reason;
  }
}

void SafetySupervisor::update_latch(const SafetyInput& in) noexcept {
  const EstopInput& e = in.estop;
  const EstopLatch before = latch_;
  if (e.hmi_estop) latch_.hmi = true;
  if (e.local_estop) latch_.local = true;
  // Each authority resets only its own latch, on the rising edge of its reset input, and
  // only once its cause is gone.
  const bool hmi_edge = e.hmi_reset && !prev_hmi_reset_;
  const bool local_edge = e.local_reset && !prev_local_reset_;
  prev_hmi_reset_ = e.hmi_reset;
  prev_local_reset_ = e.local_reset;
  if (hmi_edge && latch_.hmi) {
    if (e.hmi_estop) ++counters_.refused_estop_resets;
    else latch_.hmi = false;
  }
  if (local_edge && latch_.local) {
    if (e.local_estop) ++counters_.refused_estop_resets;
    else latch_.local = false;
  }
  if (!(latch_ == before)) ++latch_version_;
}

CommandOrigin SafetySupervisor::origin_of(const CommandInput& c) const noexcept {
  return command_origin({controller_session_, controller_writer_}, c.session_id, c.writer);
}

// The controlling session's id from another writer: counted once per distinct seq.
void SafetySupervisor::count_foreign_writer(const CommandView& v, const CommandInput& c) noexcept {
  if (!v.foreign_writer || (counted_foreign_writer_ && last_foreign_writer_seq_ == c.seq)) return;
  ++counters_.rejected_foreign_writer;
  counted_foreign_writer_ = true;
  last_foreign_writer_seq_ = c.seq;
}

void SafetySupervisor::update_control(const SafetyInput& in, CommandView& v) noexcept {
  const CommandInput& c = in.command;
  const std::int64_t now = in.now_mono_ns;
  session_ended_event_ = false;
  session_timeout_event_ = false;
  v.present = c.present && c.session_id != 0 && std::isfinite(c.age_s);
  if (v.present) {
    v.rx_ns = now - static_cast<std::int64_t>(c.age_s * 1e9);
    v.fresh = c.age_s <= cfg_.command_stale_s;
    v.value_status = check_command_values(c, cfg_.command_limits);
  }
  if (controller_session_ != 0) {
    if (in.estop.ended_session_id == controller_session_) {
      controller_session_ = 0;
      session_ended_event_ = true;
    } else {
      if (v.present && origin_of(c) == CommandOrigin::kController && v.rx_ns > controller_last_rx_ns_)
        controller_last_rx_ns_ = v.rx_ns;
      if (elapsed_s(now, controller_last_rx_ns_) > cfg_.session_timeout_s) {
        controller_session_ = 0;
        session_timeout_event_ = true;
      }
    }
  }
  const CommandOrigin origin = origin_of(c);
  v.own = v.present && (origin == CommandOrigin::kFree || origin == CommandOrigin::kController);
  v.foreign_writer = v.present && origin == CommandOrigin::kForeignWriter;
  v.foreign = v.present && !v.own;
  count_foreign_writer(v, c);
  if (v.foreign && !v.foreign_writer && !(counted_foreign_ && last_foreign_session_ == c.session_id && last_foreign_seq_ == c.seq)) {
    ++counters_.rejected_foreign_commands;
    counted_foreign_ = true;
    last_foreign_session_ = c.session_id;
    last_foreign_seq_ = c.seq;
  }
  if (v.present && v.value_status != SafetyReason::kNone &&
      !(counted_invalid_ && last_invalid_session_ == c.session_id && last_invalid_seq_ == c.seq)) {
    ++counters_.invalid_commands;
    counted_invalid_ = true;
    last_invalid_session_ = c.session_id;
    last_invalid_seq_ = c.seq;
  }
}

SafetyReason SafetySupervisor::device_fault(const SafetyInput& in, std::uint32_t& flags) noexcept {
  const DeviceInput& d = in.devices;
  const std::int64_t now = in.now_mono_ns;
  flags = 0;  // the silent motors' own bits are their no-reply codes (device_fault_flags.hpp)
  const bool imu_stale = !(d.imu_age_s <= cfg_.imu_stale_s);  // NaN counts as stale
  // Held strictly longer than the configured time.
  if (d.torque_saturated && torque_sat_since_ns_ < 0) torque_sat_since_ns_ = now;
  if (!d.torque_saturated) torque_sat_since_ns_ = -1;
  if (d.speed_saturated && speed_sat_since_ns_ < 0) speed_sat_since_ns_ = now;
  if (!d.speed_saturated) speed_sat_since_ns_ = -1;
  const bool torque_held =
      torque_sat_since_ns_ >= 0 && elapsed_s(now, torque_sat_since_ns_) > cfg_.torque_limit_hold_s;
  const bool speed_held =
      speed_sat_since_ns_ >= 0 && elapsed_s(now, speed_sat_since_ns_) > cfg_.speed_limit_hold_s;
  if (imu_stale) flags |= kFaultImuStale;
  if (d.can_bus_off) flags |= kFaultCanBusOff;
  if (torque_held) flags |= kFaultTorqueLimitHeld;
  if (speed_held) flags |= kFaultSpeedLimitHeld;
  if (in.controller.fallen) flags |= kFaultFallen;
  // Most specific cause first: a bus-off silences every motor.
  if (d.can_bus_off) return SafetyReason::kCanBusOff;
  if (d.motor_silent_mask != 0) return SafetyReason::kMotorSilent;
  if (imu_stale) return SafetyReason::kImuStale;
  if (torque_held) return SafetyReason::kTorqueLimitHeld;
  if (speed_held) return SafetyReason::kSpeedLimitHeld;
  return SafetyReason::kNone;
}

// The window p99 must stay above its threshold for degrade_latency_hold_s: one stall (a
// burst of late samples) lifts the window's p99 for at most the window's length, a link
// whose latency has really grown keeps it up. Timed in every state, so arming on a link
// that has been slow for the hold goes to DEGRADED directly.
void SafetySupervisor::update_latency(const SafetyInput& in) noexcept {
  const LinkInput& l = in.link;
  const bool high =
      l.latency_valid && std::isfinite(l.latency_p99_ms) && l.latency_p99_ms > cfg_.degrade_latency_p99_ms;
  latency_high_held_ = held_for(high, in.now_mono_ns, latency_high_since_ns_, cfg_.degrade_latency_hold_s);
}

bool SafetySupervisor::link_bad(const LinkInput& l, SafetyReason& why) const noexcept {
  if (l.loss_valid && std::isfinite(l.loss_percent_window) && l.loss_percent_window > cfg_.degrade_loss_percent) {
    why = SafetyReason::kLinkLossHigh;
    return true;
  }
  if (latency_high_held_) {
    why = SafetyReason::kLatencyHigh;
    return true;
  }
  return false;
}

// Recovery needs positive evidence on loss (always measurable on the robot); latency
// must be below its threshold when it is measured at all.
bool SafetySupervisor::link_good(const LinkInput& l) const noexcept {
  const bool loss_ok = l.loss_valid && l.loss_percent_window < cfg_.recover_loss_percent;
  const bool lat_measured = l.latency_valid && std::isfinite(l.latency_p99_ms);
  return loss_ok && (!lat_measured || l.latency_p99_ms < cfg_.recover_latency_p99_ms);
}

bool SafetySupervisor::arm_possible(const SafetyInput& in, const CommandView& v) const noexcept {
  const bool from_stop = state_ == SafetyState::kBalancing || state_ == SafetyState::kSafeStop;
  return from_stop && !in.peers.no_compatible_hmi && !store_refuses_arming(in) && checked_in(in.now_mono_ns) &&
         v.own && v.fresh && v.value_status == SafetyReason::kNone &&
         command_near_zero(in.command, cfg_.arm) &&
         std::fabs(in.controller.measured_forward_speed_mps) < cfg_.standstill_speed_mps;
}

bool SafetySupervisor::arm_triggered(const SafetyInput& in, const CommandView& v, bool possible) noexcept {
  const CommandInput& c = in.command;
  bool edge = false;
  if (v.own && v.fresh) {
    if (c.session_id != arm_session_) {
      arm_session_ = c.session_id;
      last_arm_level_ = true;  // a new session must show arm released before it counts
    }
    edge = c.setpoint.arm_request && !last_arm_level_;
    last_arm_level_ = c.setpoint.arm_request;
  } else if (!v.foreign) {
    last_arm_level_ = true;  // stream stale or absent: require a fresh release + press
  }
  const bool hold = held_for(possible && v.own && v.fresh && c.setpoint.arm_request, in.now_mono_ns,
                             arm_hold_since_ns_, cfg_.arm.hold_s);
  if (!possible) return false;
  return cfg_.arm.trigger == ArmTrigger::kRisingEdge ? edge : hold;
}

// The check-ins that count are those of the controlling session, or (nobody controls) of
// the session whose command the loop sees, which is the one that may arm. The DDS edge
// hands over only OperatorControl arrivals of the command stream's session.
void SafetySupervisor::update_checkin(const SafetyInput& in) noexcept {
  const std::uint64_t target =
      controller_session_ != 0 ? controller_session_ : (in.command.present ? in.command.session_id : 0);
  if (target != checkin_session_) {
    checkin_session_ = target;
    checkin_rx_ns_ = -1;
  }
  const OperatorInput& op = in.op;
  if (target != 0 && op.checkin_present && op.checkin_session_id == target && op.checkin_rx_mono_ns > checkin_rx_ns_)
    checkin_rx_ns_ = op.checkin_rx_mono_ns;
}

bool SafetySupervisor::checked_in(std::int64_t now_ns) const noexcept {
  return checkin_session_ != 0 && checkin_rx_ns_ >= 0 &&
         elapsed_s(now_ns, checkin_rx_ns_) <= cfg_.operator_checkin_timeout_s;
}

// automatic: whenever the controller can balance; operator_enable: only in the step of an
// operator enable. An enable that does not start balancing (not IDLE, controller not ready,
// moving, fallen, latched, faulted) is refused and counted; it is not remembered.
bool SafetySupervisor::balance_start_allowed(const SafetyInput& in, bool can_balance) noexcept {
  const bool allowed = cfg_.balance_start == BalanceStart::kAutomatic || in.op.enable;
  enabled_this_step_ = allowed && can_balance && in.op.enable;
  return allowed && can_balance;
}

bool SafetySupervisor::store_refuses_arming(const SafetyInput& in) const noexcept {
  return cfg_.latch_store_required && in.store.latch_save_failed;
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
  const bool standstill = std::fabs(in.controller.measured_forward_speed_mps) < cfg_.standstill_speed_mps;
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
    const bool ramp_done = std::fabs(in.controller.reference_forward_speed_mps) < cfg_.standstill_speed_mps &&
                           std::fabs(in.controller.reference_forward_accel_mps2) < kRampDoneAccelMps2;
    if (active_ && standstill && ramp_done) lowering_ = true;
    if (active_ && ((lowering_ && standstill && in.controller.height_settled) || fault != SafetyReason::kNone ||
                    fallen || !ready || elapsed_s(now, estop_entered_ns_) >= cfg_.estop_max_stop_s))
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
          enter(SafetyState::kBalancing, cfg_.balance_start == BalanceStart::kAutomatic ? SafetyReason::kControllerReady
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
          if (link_bad(in.link, why)) enter(SafetyState::kDegraded, why, now);
          else enter(SafetyState::kTeleoperated, SafetyReason::kArmed, now);
        }
        break;
      case SafetyState::kTeleoperated:
      case SafetyState::kDegraded: {
        SafetyReason stop = SafetyReason::kNone;
        if (session_ended_event_) stop = SafetyReason::kSessionEnded;
        else if (session_timeout_event_) stop = SafetyReason::kSessionTimedOut;
        else if (elapsed_s(now, controller_last_rx_ns_) > cfg_.command_stale_s) stop = SafetyReason::kCommandStale;
        else if (v.own && v.value_status != SafetyReason::kNone) stop = v.value_status;
        else if (!checked_in(now)) stop = SafetyReason::kOperatorCheckinLost;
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
  if (out.commands_drive) out.command_status = SafetyReason::kNone;
  else if (in.peers.no_compatible_hmi && !driving) out.command_status = SafetyReason::kNoCompatibleHmi;
  else if (store_refuses_arming(in) && !driving) out.command_status = SafetyReason::kLatchSaveFailed;
  else if (!v.present) out.command_status = SafetyReason::kNoCommand;
  else if (v.foreign) out.command_status = SafetyReason::kForeignSession;
  else if (v.value_status != SafetyReason::kNone) out.command_status = v.value_status;
  else if (!v.fresh) out.command_status = SafetyReason::kCommandStale;
  else if (state_ == SafetyState::kIdle && cfg_.balance_start == BalanceStart::kOperatorEnable)
    out.command_status = SafetyReason::kNotEnabled;
  else if (!checked_in(in.now_mono_ns)) out.command_status = SafetyReason::kOperatorCheckinLost;
  else out.command_status = SafetyReason::kNotArmed;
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

}  // namespace satyrr::robot::safety
