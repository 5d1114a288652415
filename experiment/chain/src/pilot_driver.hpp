#pragma once
// The simulated pilot at the HMI: PilotModel's wish (from its delayed first-person view of
// the true pose) through the inverse of the pilot's own mapping, onto the input device: the
// pilot's body (a lean / twist target of the simulated HMI's pilot) or hand (a stick
// deflection through the hand's lag, as joystick events). Idle until the robot is armed, and
// throughout a stand-still run.
#include <optional>

#include "lockstep_hmi.hpp"
#include "satyrr/experiment/experiment_run.hpp"
#include "satyrr/experiment/pilot_model.hpp"
#include "satyrr/robot/sim/plant.hpp"

namespace satyrr::experiment {

class PilotDriver {
 public:
  // `spec` outlives the driver; `pilot`: the run's pilot (vary_for_run).
  PilotDriver(const RunSpec& spec, const PilotParams& pilot);
  // The robot was armed: the pilot sees the countdown, the go signal at run time `go_s`.
  void start(double go_s);
  // Each HMI step, before HmiLoop's: `plant` holds the robot's true state now.
  void step(double run_t_s, const robot::sim::Plant& plant, LockStepHmi& hmi);
  const PilotWish& wish() const noexcept { return wish_; }

 private:
  // The wish as the mapping's input: forward lean (m) and twist (rad).
  void invert_mapping(const hmi::PilotProfile& p, double& lean_m, double& twist_rad) const;
  void to_stick(const hmi::PilotProfile& p, double lean_m, double twist_rad, PipedJoystick& js);

  const RunSpec& spec_;
  PilotParams params_;
  std::optional<PilotModel> model_;
  PilotWish wish_{};
  double stick_forward_ = 0.0, stick_twist_ = 0.0;  // deflections after the hand's lag
};

}  // namespace satyrr::experiment
