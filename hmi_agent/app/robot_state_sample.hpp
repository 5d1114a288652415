#pragma once
// The HMI's view of a received RobotState (what HmiLoop takes): hmi_agent's DDS edge and the
// experiment harness's lock-step chain make it the same way. Pure, no allocation.
#include <satyrr_msgs/RobotState.h>
#include <satyrr_msgs/wire.hpp>

#include <cstdint>

#include "satyrr/hmi/loop/robot_state_sample.hpp"

namespace satyrr::hmi {

RobotStateSample to_robot_state_sample(const satyrr::wire::RobotState& m, std::int64_t rx_mono_ns);

}  // namespace satyrr::hmi
