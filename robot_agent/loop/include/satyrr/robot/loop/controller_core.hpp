#pragma once
// ControllerCore: the balance controller alone as RobotLoop's step core, following a
// reference set directly (no safety supervisor, no operator command): the core of the
// controller-level harnesses (tests/control, tests/sim_io) and the control benchmark.
//
//   RobotLoop<ControllerCore> loop(sim, loop_period_from_seconds(cfg.loop_period_s), cfg);
//   loop.core().set_reference(reference);
//   loop.step(sim.now_mono_ns(), sim.now_mono_ns());
#include "satyrr/robot/control/balance_controller.hpp"
#include "satyrr/robot/loop/robot_step.hpp"

namespace satyrr::robot {

class ControllerCore {
 public:
  explicit ControllerCore(const control::ControlConfig& config) : controller_(config) {}

  void set_reference(const control::ReferenceCommand& reference) noexcept {
    reference_ = reference;
  }
  const control::ReferenceCommand& reference() const { return reference_; }
  // The controller on the step's devices and time; out.safety is left as it is.
  void step(const RobotStepInput& in, RobotStepOutput& out) noexcept {
    controller_.step({in.motors, in.imu, reference_, in.device_now_mono_ns, in.dt_s}, co_);
    out.motors = co_.command;
    out.control = co_.status;
  }

  control::BalanceController& controller() { return controller_; }
  const control::BalanceController& controller() const { return controller_; }

 private:
  control::BalanceController controller_;
  control::ReferenceCommand reference_{};
  control::ControlOutput co_{};
};

}  // namespace satyrr::robot
