#include "satyrr/robot/safety/arm_edge.hpp"

namespace satyrr::robot::safety {

bool ArmEdge::update(const CommandInput& c, const CommandVerdict& v, bool possible,
                     std::int64_t now_ns, const ArmConfig& arm) noexcept {
  bool edge = false;
  if (v.own && v.fresh) {
    if (c.session_id != session_) {
      session_ = c.session_id;
      last_level_ = true;  // a new session must show arm released before it counts
    }
    edge = c.setpoint.arm_request && !last_level_;
    last_level_ = c.setpoint.arm_request;
  } else if (!v.foreign) {
    last_level_ = true;  // stream stale or absent: require a fresh release + press
  }
  const bool held =
      hold_.held(possible && v.own && v.fresh && c.setpoint.arm_request, now_ns, arm.hold_s);
  if (!possible) return false;
  return arm.trigger == ArmTrigger::kRisingEdge ? edge : held;
}

}  // namespace satyrr::robot::safety
