#pragma once
// The robot's conversions between the wire types and its loop's plain structs, in one place:
// what arrives (TeleopCommand, OperatorControl, the HMI's PassivityPort) into the loop's
// samples, and a step's output into what it publishes (RobotState's step fields,
// ForceFeedback, the robot's PassivityPort). robot_agent's DDS edge and the experiment
// harness's lock-step chain use the same ones, as the HMI's edge and the harness share
// hmi_wire_convert. Headers (stamps, sequence numbers) are the caller's. Pure, no allocation.
#include <satyrr_msgs/ForceFeedback.h>
#include <satyrr_msgs/OperatorControl.h>
#include <satyrr_msgs/PassivityPort.h>
#include <satyrr_msgs/RobotState.h>
#include <satyrr_msgs/TeleopCommand.h>

#include <cstdint>
#include <satyrr_msgs/wire.hpp>

#include "satyrr/agent/passivity_wire.hpp"
#include "satyrr/common/passivity_port.hpp"
#include "satyrr/common/teleop_setpoint.hpp"
#include "satyrr/common/writer_id.hpp"
#include "satyrr/robot/control/control_config.hpp"
#include "satyrr/robot/loop/command_sample.hpp"
#include "satyrr/robot/loop/robot_step.hpp"

namespace satyrr::robot {

// Wire -> loop. The IDL's values as plain structs, once per sample (an unknown mode is stop).
TeleopSetpoint to_setpoint(const satyrr::wire::TeleopCommand& m) noexcept;
// A received command with the DataWriter that wrote it and its reception stamps.
CommandSample to_command_sample(const satyrr::wire::TeleopCommand& m, const WriterId& writer,
                                std::int64_t rx_realtime_ns, std::int64_t rx_mono_ns) noexcept;
// The sample's own fields (writer and reception stamp left default).
OperatorSample to_operator_sample(const satyrr::wire::OperatorControl& m) noexcept;
OperatorSample to_operator_sample(const satyrr::wire::OperatorControl& m, const WriterId& writer,
                                  std::int64_t rx_mono_ns) noexcept;
// The HMI's port of the passivity network; false (and `r` untouched) for another side's.
bool to_hmi_port_report(const satyrr::wire::PassivityPort& m, std::int64_t rx_mono_ns,
                        agent::PeerPortReport& r) noexcept;

// Loop -> wire. The RobotState fields that come from one step's output: safety state and
// reason, the controlling session, whether the motors are damped, the estimate, the reference
// speed, the torques. The edge adds the command echo, the counters and the telemetry.
void fill_robot_state(const RobotStepOutput& out, satyrr::wire::RobotState& m) noexcept;
// The robot's limits the HMI maps into (RobotState.top_speed_mps, .max_yaw_rate_radps): its
// reference's caps. Set once; every RobotState carries them.
void fill_robot_limits(const control::ReferenceConfig& reference,
                       satyrr::wire::RobotState& m) noexcept;
// The disturbance estimate as the body force along +x (robot frame = HMI frame: x forward);
// zero when not valid.
void fill_force_feedback(bool valid, double body_force_n, satyrr::wire::ForceFeedback& m) noexcept;
// The robot's port of the passivity network.
void fill_robot_port(const agent::PortSample& s, const passivity::PortEnergies& e,
                     satyrr::wire::PassivityPort& m) noexcept;

}  // namespace satyrr::robot
