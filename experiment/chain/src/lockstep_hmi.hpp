#pragma once
// The HMI side of the lock-step chain: hmi_agent's configuration with the run's pilot
// profile, input and mapping; the simulated HMI (the pilot's body on the force plate and
// torso actuators: raw load cells, actuator lengths) or a joystick fed by the pilot's hand;
// HmiLoop (the agent's step: link, arming, pipeline); taking RobotState and producing
// TeleopCommand, OperatorControl and HmiState as CDR bytes through the agent's own
// conversions (hmi_wire_convert).
#include <satyrr_msgs/HmiStatePubSubTypes.h>
#include <satyrr_msgs/OperatorControlPubSubTypes.h>
#include <satyrr_msgs/RobotStatePubSubTypes.h>
#include <satyrr_msgs/TeleopCommandPubSubTypes.h>

#include <cstdint>
#include <memory>
#include <satyrr_msgs/wire.hpp>

#include "chain_link.hpp"
#include "chain_time.hpp"
#include "hmi_agent_config.hpp"
#include "joystick_pipe.hpp"
#include "satyrr/experiment/experiment_run.hpp"
#include "satyrr/hmi/loop/hmi_loop.hpp"
#include "satyrr/hmi_io/sim_hmi_device.hpp"
#include "wire_codec.hpp"
#include "wire_log.hpp"

namespace satyrr::experiment {

class LockStepHmi {
 public:
  // Setup: throws on a config error or when the joystick's pipe cannot be made. `pilot`: the
  // run's pilot (its body's lag and bandwidths).
  LockStepHmi(const RunSpec& spec, const PilotParams& pilot);
  LockStepHmi(const LockStepHmi&) = delete;
  LockStepHmi& operator=(const LockStepHmi&) = delete;

  // The RobotStates due on the link at `t` (before the pilot acts on the device).
  void receive(const ChainTime& t, ChainLink& link) noexcept;
  // HmiLoop's step, then onto the link: TeleopCommand (every step), OperatorControl (every
  // check-in period); HmiState (at its rate) only into the kept trace.
  void step(const ChainTime& t, ChainLink& link, WireLog& log);

  const hmi::PilotProfile& profile() const noexcept { return cfg_.setup.core.pilot; }
  const hmi::HmiLoopOutput& output() const noexcept { return loop_.output(); }
  hmi_sim::SimulatedPilot& pilot_body() noexcept { return device_.pilot(); }
  PipedJoystick* joystick() noexcept { return joystick_.get(); }  // null: torso input

 private:
  hmi::HmiAgentConfig cfg_;
  hmi_io::SimHmiDevice device_;
  std::unique_ptr<PipedJoystick> joystick_;
  hmi::HmiLoop loop_;
  hmi::HmiLoopInput in_;
  std::int64_t operator_period_ns_, hmi_state_period_ns_;
  std::int64_t next_operator_ns_ = 0, next_hmi_state_ns_ = 0;
  WireCodec<satyrr::wire::RobotStatePubSubType, satyrr::wire::RobotState> state_codec_;
  WireCodec<satyrr::wire::TeleopCommandPubSubType, satyrr::wire::TeleopCommand> command_codec_;
  WireCodec<satyrr::wire::OperatorControlPubSubType, satyrr::wire::OperatorControl> operator_codec_;
  WireCodec<satyrr::wire::HmiStatePubSubType, satyrr::wire::HmiState> hmi_state_codec_;
  satyrr::wire::RobotState state_rx_;
  satyrr::wire::TeleopCommand command_msg_;
  satyrr::wire::OperatorControl operator_msg_;
  satyrr::wire::HmiState hmi_state_msg_;
  std::uint32_t command_seq_ = 0, operator_seq_ = 0, hmi_state_seq_ = 0;
};

}  // namespace satyrr::experiment
