#include "satyrr/robot/safety/estop_settle.hpp"

#include "satyrr/robot/safety/hold_timer.hpp"

namespace satyrr::robot::safety {

void EstopSettle::step(const SettleInput& in, const SafetyConfig& cfg) noexcept {
  if (balancing_ && in.standstill && in.ramp_done) lowering_ = true;
  if (balancing_ && ((lowering_ && in.standstill && in.height_settled) || in.fault || in.fallen ||
                     !in.ready || elapsed_s(in.now_ns, entered_ns_) >= cfg.estop_max_stop_s))
    balancing_ = false;
}

}  // namespace satyrr::robot::safety
