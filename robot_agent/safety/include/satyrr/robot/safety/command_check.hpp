#pragma once
// Checks of a raw command's values: finiteness, absolute limits, "near zero" for arming.
#include "satyrr/robot/safety/safety_config.hpp"
#include "satyrr/robot/safety/safety_io.hpp"

namespace satyrr::robot::safety {

// kNone when every value is finite and |value| <= its limit; else kCommandNonFinite
// (checked first: NaN/Inf anywhere) or kCommandOutOfRange. All fields are checked,
// whatever the mode: a broken value anywhere means a broken sender.
SafetyReason check_command_values(const CommandInput& c, const CommandLimits& limits) noexcept;

// True when the command would not move the robot: stop mode, or the fields of its mode
// within the arm thresholds (velocity: |v|, |yaw rate|; acceleration: |tilt|, |tilt rate|,
// |yaw rate|).
bool command_near_zero(const CommandInput& c, const ArmConfig& arm) noexcept;

}  // namespace satyrr::robot::safety
