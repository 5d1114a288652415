#pragma once
// Plain input and output of one robot step core (RobotCore in the agent; ControllerCore in
// controller-level harnesses), filled by RobotLoop from the devices and the DDS side's inputs.
#include <cstdint>

#include "satyrr/robot/control/balance_controller.hpp"
#include "satyrr/robot/imu.hpp"
#include "satyrr/robot/loop/command_sample.hpp"
#include "satyrr/robot/motor_set.hpp"
#include "satyrr/robot/safety/safety_io.hpp"

namespace satyrr::robot {

struct RobotStepInput {
  MotorSetReading motors;
  ImuSample imu;
  std::int64_t device_now_mono_ns = 0;  // clock of the device stamps (plant time in lock-step)
  std::int64_t now_mono_ns = 0;         // the robot computer's clock (command ages, timeouts)
  double dt_s = 0.0;
  bool command_present = false;
  CommandSample command;  // newest command of any session (valid if present)
  safety::LinkInput link;
  safety::EstopInput estop;
  safety::PeerInput peers;
  safety::OperatorInput op;
  safety::StoreInput store;
};

struct RobotStepOutput {
  MotorSetCommand motors;
  control::ControlStatus control;
  safety::SafetyOutput safety;
  bool controller_reset = false;  // the fall latch was cleared this step (robot upright again)
};

// What RobotLoop needs of its core.
template <class Core>
concept RobotStepCore = requires(Core& core, const RobotStepInput& in, RobotStepOutput& out) {
  { core.step(in, out) }
  noexcept;
};

}  // namespace satyrr::robot
