#pragma once
// The HMI's conversions between the wire types and its loop's structs: the view of a received
// RobotState (what HmiLoop takes), and the TeleopCommand and HmiState of a step. hmi_agent's
// DDS edge and the experiment harness's lock-step chain use the same ones. Pure, no allocation.
#include <satyrr_msgs/HmiState.h>
#include <satyrr_msgs/RobotState.h>
#include <satyrr_msgs/TeleopCommand.h>

#include <cstdint>
#include <satyrr_msgs/wire.hpp>

#include "satyrr/hmi/loop/hmi_loop.hpp"
#include "satyrr/hmi/loop/robot_state_sample.hpp"

namespace satyrr::hmi {

RobotStateSample to_robot_state_sample(const satyrr::wire::RobotState& m, std::int64_t rx_mono_ns);
// The step's set-point and input source (header left to the caller).
void to_msg(const HmiLoopOutput& o, satyrr::wire::TeleopCommand& m);
// The pipeline's fields of HmiState (stop reason, link, e-stop and header left to the caller).
void to_msg(const HmiStepOutput& o, satyrr::wire::HmiState& m);
// The step's HmiState: the pipeline's fields, the stop reason, the link and the operator's
// e-stop (header left to the caller).
void to_msg(const HmiLoopOutput& o, bool estop, satyrr::wire::HmiState& m);

}  // namespace satyrr::hmi
