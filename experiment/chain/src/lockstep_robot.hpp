#pragma once
// The robot side of the lock-step chain: robot_agent's configuration, its devices at frame
// level (Mini Cheetah CAN frames on the virtual bus, VN-100 packets through the real parser)
// over the simulated plant, and RobotLoop<RobotCore> (the agent's safety supervisor and
// controller), taking TeleopCommand / OperatorControl and producing RobotState as CDR bytes
// through the agent's own conversions (robot_wire_convert).
#include <satyrr_msgs/OperatorControlPubSubTypes.h>
#include <satyrr_msgs/RobotStatePubSubTypes.h>
#include <satyrr_msgs/TeleopCommandPubSubTypes.h>

#include <cstdint>
#include <satyrr_msgs/wire.hpp>
#include <span>

#include "chain_link.hpp"
#include "chain_time.hpp"
#include "robot_config.hpp"
#include "robot_devices.hpp"
#include "satyrr/experiment/experiment_run.hpp"
#include "satyrr/robot/core/robot_core.hpp"
#include "satyrr/robot/loop/robot_loop.hpp"
#include "wire_codec.hpp"

namespace satyrr::experiment {

class LockStepRobot {
 public:
  // Setup: throws on a config error.
  explicit LockStepRobot(const RunSpec& spec);
  LockStepRobot(const LockStepRobot&) = delete;
  LockStepRobot& operator=(const LockStepRobot&) = delete;

  // One robot period at `t`: the push (once armed), the commands and operator controls due
  // on the link, RobotLoop's step, then RobotState onto the link. Returns its CDR bytes
  // (valid until the next step).
  std::span<const std::uint8_t> step(const ChainTime& t, ChainLink& link);

  const robot::RobotStepOutput& output() const noexcept { return loop_.output(); }
  // The newest command the robot received (zero before the first).
  const TeleopSetpoint& command() const noexcept { return loop_.inputs().command.setpoint; }
  const robot::sim::Plant& plant() const noexcept { return sim_.plant(); }
  std::int64_t period_ns() const noexcept { return loop_.period().period_ns; }
  double top_speed_mps() const noexcept { return cfg_.control.reference.top_speed_mps; }
  std::uint64_t states_sent() const noexcept { return states_sent_; }

 private:
  void take_inputs(const ChainTime& t, ChainLink& link, robot::RobotLoopInputs& in) noexcept;
  void push(const ChainTime& t) noexcept;

  robot::RobotAgentConfig cfg_;
  robot::RobotDevices devices_;
  robot::sim::SimulatedRobot& sim_;
  robot::RobotLoop<robot::core::RobotCore> loop_;
  double push_force_n_;
  double push_from_s_, push_until_s_;
  WriterId command_writer_, operator_writer_;
  WireCodec<satyrr::wire::TeleopCommandPubSubType, satyrr::wire::TeleopCommand> command_codec_;
  WireCodec<satyrr::wire::OperatorControlPubSubType, satyrr::wire::OperatorControl> operator_codec_;
  WireCodec<satyrr::wire::RobotStatePubSubType, satyrr::wire::RobotState> state_codec_;
  satyrr::wire::TeleopCommand command_rx_;
  satyrr::wire::OperatorControl operator_rx_;
  satyrr::wire::RobotState state_msg_;
  std::uint32_t state_seq_ = 0;
  std::uint64_t states_sent_ = 0;
};

}  // namespace satyrr::experiment
