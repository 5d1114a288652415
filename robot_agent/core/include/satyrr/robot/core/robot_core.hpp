#pragma once
// The robot's control step, pure (no DDS, no clocks, no I/O): the safety supervisor decides
// what the operator's command may do, the balance controller turns it into motor commands,
// and the supervisor's motor mode has the last word (balancing, or damped — never limp).
//
//   step:  safety(prev. controller status, command, link, e-stop, devices)
//          -> reference command (operator's, capped; or the state's stop profile; the
//             e-stop's settle phase also lowers the height to control.height.min_height_m)
//          -> BalanceController (estimate, LQR, height/yaw PD, limits, fall detection)
//          -> damping override when the supervisor says so
#include "satyrr/robot/control/balance_controller.hpp"
#include "satyrr/robot/loop/robot_step.hpp"
#include "satyrr/robot/safety/safety_supervisor.hpp"

namespace satyrr::robot::core {

class RobotCore {
 public:
  RobotCore(const control::ControlConfig& control, const safety::SafetyConfig& safety,
            safety::EstopLatch restored_latch, bool latch_store_corrupt);
  // The agent's start: latch store and run marker (safety::supervisor_start()).
  RobotCore(const control::ControlConfig& control, const safety::SafetyConfig& safety,
            const safety::SupervisorStart& start);
  void step(const RobotStepInput& in, RobotStepOutput& out) noexcept;
  const control::BalanceController& controller() const { return controller_; }

 private:
  // The IMU sample age for the supervisor (infinite: no sample yet, stale).
  double imu_age_s(const RobotStepInput& in) const noexcept;

  control::BalanceController controller_;
  safety::SafetySupervisor supervisor_;
  control::ControlStatus last_status_{};
  bool last_lowered_ = false;    // last step asked the controller for its minimum height
  bool last_balancing_ = false;  // last step's motors balanced (its controller output was applied)
  double upright_reset_pitch_rad_;
};

}  // namespace satyrr::robot::core
