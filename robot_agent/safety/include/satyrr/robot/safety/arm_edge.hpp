#pragma once
// The operator's arm trigger (SAFETY.md "Arming"): rising_edge — arm_request seen false then
// true in fresh commands of one session (a new session, or a stale or absent stream, resets the
// detector to "held": a stuck button never re-arms); hold — arm_request true for arm.hold_s
// while arming is possible throughout. Pure.
#include <cstdint>

#include "satyrr/robot/safety/control_session.hpp"
#include "satyrr/robot/safety/hold_timer.hpp"
#include "satyrr/robot/safety/safety_config.hpp"
#include "satyrr/robot/safety/safety_io.hpp"

namespace satyrr::robot::safety {

class ArmEdge {
 public:
  // Once per step. `possible`: every other arming condition holds this step. True: arm now.
  bool update(const CommandInput& c, const CommandVerdict& v, bool possible, std::int64_t now_ns,
              const ArmConfig& arm) noexcept;

 private:
  std::uint64_t session_ = 0;
  bool last_level_ = true;  // unknown counts as held: an edge needs a low first
  HoldTimer hold_;
};

}  // namespace satyrr::robot::safety
