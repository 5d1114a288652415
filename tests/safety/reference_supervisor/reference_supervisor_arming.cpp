// FROZEN REFERENCE (tests only), see reference_supervisor.hpp.
// SafetySupervisor: arming, the operator check-in and the balance start.
#include <cmath>

#include "reference_supervisor_detail.hpp"

namespace satyrr::robot::safety_reference {
using namespace supervisor_detail;

bool SafetySupervisor::arm_possible(const SafetyInput& in, const CommandView& v) const noexcept {
  const bool from_stop = state_ == SafetyState::kBalancing || state_ == SafetyState::kSafeStop;
  return from_stop && !in.peers.no_compatible_hmi && !store_refuses_arming(in) &&
         checked_in(in.now_mono_ns) && v.own && v.fresh && v.value_status == SafetyReason::kNone &&
         command_near_zero(in.command, cfg_.arm) &&
         std::fabs(in.controller.measured_forward_speed_mps) < cfg_.standstill_speed_mps;
}

bool SafetySupervisor::arm_triggered(const SafetyInput& in, const CommandView& v,
                                     bool possible) noexcept {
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
  const std::uint64_t target = controller_session_ != 0
                                   ? controller_session_
                                   : (in.command.present ? in.command.session_id : 0);
  if (target != checkin_session_) {
    checkin_session_ = target;
    checkin_rx_ns_ = -1;
  }
  const OperatorInput& op = in.op;
  if (target != 0 && op.checkin_present && op.checkin_session_id == target &&
      op.checkin_rx_mono_ns > checkin_rx_ns_)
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
}  // namespace satyrr::robot::safety_reference
