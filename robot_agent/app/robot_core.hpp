#pragma once
// The robot's control step, pure (no DDS, no clocks, no I/O): the safety supervisor decides
// what the operator's command may do, the balance controller turns it into motor commands,
// and the supervisor's motor mode has the last word (balancing, or damped — never limp).
//
//   step:  safety(prev. controller status, command, link, e-stop, devices)
//          -> reference command (operator's, capped; or stop ramp)
//          -> BalanceController (estimate, LQR, height/yaw PD, limits, fall detection)
//          -> damping override when the supervisor says so
#include <cstdint>

#include "command_sample.hpp"
#include "satyrr/robot/control/balance_controller.hpp"
#include "satyrr/robot/safety/safety_supervisor.hpp"

namespace satyrr::robot {

struct RobotStepInput {
  MotorSetReading motors;
  ImuSample imu;
  std::int64_t device_now_mono_ns = 0;  // clock of the device stamps (plant time in lock-step)
  std::int64_t now_mono_ns = 0;         // the robot computer's clock (command ages, timeouts)
  double dt_s = 0.0;
  bool command_present = false;
  CommandSample command;                // newest command of any session (valid if present)
  safety::LinkInput link;
  safety::EstopInput estop;
};

struct RobotStepOutput {
  MotorSetCommand motors;
  control::ControlStatus control;
  safety::SafetyOutput safety;
  bool controller_reset = false;        // the fall latch was cleared this step (robot upright again)
};

class RobotCore {
 public:
  RobotCore(const control::ControlConfig& control, const safety::SafetyConfig& safety,
            safety::EstopLatch restored_latch, bool latch_store_corrupt);
  void step(const RobotStepInput& in, RobotStepOutput& out) noexcept;
  const control::BalanceController& controller() const { return controller_; }

 private:
  control::BalanceController controller_;
  safety::SafetySupervisor supervisor_;
  control::ControlStatus last_status_{};
  double upright_reset_pitch_rad_;
};

}  // namespace satyrr::robot
