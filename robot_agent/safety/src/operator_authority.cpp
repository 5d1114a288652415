#include "satyrr/robot/safety/operator_authority.hpp"

#include "satyrr/robot/safety/authority_rule.hpp"

namespace satyrr::robot::safety {

bool OperatorAuthority::owner_gone(std::int64_t now_mono_ns) const noexcept {
  return !owner_known_ || owner_ended_ ||
         static_cast<double>(now_mono_ns - owner_last_mono_ns_) * 1e-9 > kOwnerSilenceS;
}

void OperatorAuthority::update(const OperatorAuthorityInput& in, EstopInput& e) noexcept {
  const bool new_assertion = in.assertions != seen_assertions_;
  const bool new_reset = in.resets != seen_resets_;
  seen_assertions_ = in.assertions;
  seen_resets_ = in.resets;

  // The owner: whose assertion set the clear HMI latch (clear -> set), nobody else. A latch
  // already set when asserted (restored from the latch file, a corrupt store: owner unknown)
  // takes no owner: it stays without one until it is cleared (issue 27 item 1).
  if (!in.latch.hmi && !new_assertion) owner_known_ = false;
  if (new_assertion && !in.latch.hmi) {
    owner_known_ = true;
    owner_ = in.assertion;
    owner_last_mono_ns_ = in.assertion.rx_mono_ns;
    owner_ended_ = false;
  }
  const auto heard = [&](const OperatorNote& n) {
    if (!is_owner(n)) return;
    if (n.rx_mono_ns > owner_last_mono_ns_) owner_last_mono_ns_ = n.rx_mono_ns;
    owner_ended_ = owner_ended_ || n.session_ended;
  };
  if (new_assertion) heard(in.assertion);
  const bool controller =
      in.controller_present &&
      from_controller(in.control, in.controller.session_id, in.controller.writer);
  if (in.controller_present) heard(in.controller);

  e.hmi_estop = new_assertion || (controller && in.controller.estop);
  e.hmi_reset = false;
  if (new_reset && in.latch.hmi) {
    const bool by_owner = is_owner(in.reset);
    if (hmi_reset_allowed(by_owner, owner_gone(in.now_mono_ns), in.authenticated_hmis))
      e.hmi_reset = true;
    else
      ++refused_resets_;
  }
  // At the robot: the local reset also resets an HMI latch nobody can reset any more.
  if (in.local_reset && !prev_local_reset_ && in.latch.hmi &&
      local_reset_clears_hmi_latch(owner_gone(in.now_mono_ns)))
    e.hmi_reset = true;
  prev_local_reset_ = in.local_reset;
  e.ended_session_id = controller && in.controller.session_ended ? in.controller.session_id : 0;
}

}  // namespace satyrr::robot::safety
