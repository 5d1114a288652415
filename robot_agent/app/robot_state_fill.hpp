#pragma once
// The RobotState fields that come from one loop step's output (safety state and reason, the
// controlling session, the estimate, the reference speed, the torques): robot_agent's DDS
// edge and the experiment harness's lock-step chain fill them the same way. The edge adds
// the command echo, the counters and the telemetry. Pure, no allocation.
#include <satyrr_msgs/RobotState.h>
#include <satyrr_msgs/wire.hpp>

#include "satyrr/robot/loop/robot_step.hpp"

namespace satyrr::robot {

void fill_robot_state(const RobotStepOutput& out, satyrr::wire::RobotState& m) noexcept;

}  // namespace satyrr::robot
