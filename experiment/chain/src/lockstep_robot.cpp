#include "lockstep_robot.hpp"

#include "lockstep_wire.hpp"
#include "robot_wire_convert.hpp"
#include "run_seeds.hpp"

namespace satyrr::experiment {
namespace {

// The run starts unlatched from a sound (absent) latch store: no persistence in a run.
constexpr bool kLatchStoreCorrupt = false;

// robot_agent's config with the run's plant: its integration rate, seeds, overrides.
robot::RobotAgentConfig robot_config_for(const RunSpec& spec) {
  robot::RobotAgentConfig c = robot::load_robot_agent_config(spec.robot_config);
  c.sim.integration_rate_hz = spec.plant_integration_rate_hz;
  c.sim.seed = spec.seed;
  c.sim_bus.seed = can_bus_seed(spec.seed);
  if (spec.actuation_delay_s >= 0.0) c.sim.actuation_delay_s = spec.actuation_delay_s;
  if (spec.wheel_coulomb_friction_nm >= 0.0) {
    c.sim.wheel_coulomb_friction_nm = spec.wheel_coulomb_friction_nm;
  }
  c.devices.sim_lock_step = true;
  return c;
}

}  // namespace

LockStepRobot::LockStepRobot(const RunSpec& spec)
    : cfg_(robot_config_for(spec)),
      devices_(cfg_, kChainOriginNs),
      sim_(*devices_.simulation()),
      loop_(devices_, robot::loop_period_from_rate(cfg_.base.loop.rate_hz), cfg_.control,
            cfg_.safety, robot::safety::EstopLatch{}, kLatchStoreCorrupt),
      push_force_n_(spec.push_force_n),
      push_from_s_(spec.push_from_s),
      push_until_s_(spec.push_until_s),
      command_writer_(hmi_writer(kCommandWriterEntity)),
      operator_writer_(hmi_writer(kOperatorWriterEntity)) {
  devices_.motors().enable();
  robot::fill_robot_limits(cfg_.control.reference, state_msg_);
}

// A horizontal push on the body during [push_from_s, push_until_s) of the run.
void LockStepRobot::push(const ChainTime& t) noexcept {
  if (push_force_n_ == 0.0 || !t.armed) return;
  const bool on = t.run_t_s >= push_from_s_ && t.run_t_s < push_until_s_;
  sim_.plant().set_external_body_force(on ? push_force_n_ : 0.0);
}

// What robot_agent's edge hands the loop, from the samples due on the link (the harness's
// HMI is the one session: its samples are the controlling participant's and its check-in).
void LockStepRobot::take_inputs(const ChainTime& t, ChainLink& link,
                                robot::RobotLoopInputs& in) noexcept {
  std::span<const std::uint8_t> bytes;
  while (link.commands.receive(t.t_ns, bytes)) {
    if (!command_codec_.decode(bytes, command_rx_)) continue;
    in.command = robot::to_command_sample(command_rx_, command_writer_, t.now_ns, t.now_ns);
    in.command_present = true;
  }
  while (link.operator_controls.receive(t.t_ns, bytes)) {
    if (!operator_codec_.decode(bytes, operator_rx_)) continue;
    in.operator_present = true;
    in.operator_sample = robot::to_operator_sample(operator_rx_, operator_writer_, t.now_ns);
    in.checkin_present = true;
    in.checkin = {operator_rx_.header().session_id(), t.now_ns};
  }
}

std::span<const std::uint8_t> LockStepRobot::step(const ChainTime& t, ChainLink& link) {
  push(t);
  loop_.step(t.now_ns, t.now_ns,
             [&](robot::RobotLoopInputs& in) noexcept { take_inputs(t, link, in); });
  // RobotState, as robot_agent's edge fills it from the step (no echo, counters, telemetry).
  stamp_lockstep_header(state_msg_.header(), kRobotSessionId, ++state_seq_, t.now_ns);
  robot::fill_robot_state(loop_.output(), state_msg_);
  const std::span<const std::uint8_t> bytes = state_codec_.encode(state_msg_);
  link.states.send(t.t_ns, bytes);
  ++states_sent_;
  return bytes;
}

}  // namespace satyrr::experiment
