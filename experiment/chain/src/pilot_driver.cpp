#include "pilot_driver.hpp"

#include <cmath>

#include "run_seeds.hpp"
#include "satyrr/hmi_sim/operator_model.hpp"

namespace satyrr::experiment {
namespace {

constexpr double kGravityMps2 = 9.81;

}  // namespace

PilotDriver::PilotDriver(const RunSpec& spec, const PilotParams& pilot)
    : spec_(spec), params_(pilot) {}

void PilotDriver::start(double go_s) {
  model_.emplace(spec_.course, params_, go_s, pilot_model_seed(spec_.seed));
}

void PilotDriver::invert_mapping(const hmi::PilotProfile& p, double& lean_m,
                                 double& twist_rad) const {
  lean_m = 0.0;
  twist_rad = 0.0;
  if (!wish_.go) return;
  if (p.mapping == hmi::MappingMode::kVelocity) {
    lean_m = wish_.speed_mps == 0.0 ? 0.0 : hmi_sim::invert_two_slope(p.velocity, wish_.speed_mps);
  } else {
    // The acceleration the pilot wants (gain x speed error) as the tilt that gives it.
    const double tilt_rad =
        params_.speed_gain_per_s * (wish_.speed_mps - wish_.seen_speed_mps) / kGravityMps2;
    lean_m = p.pivot_height_m * std::tan(hmi_sim::invert_tilt(p.tilt, tilt_rad));
  }
  twist_rad =
      wish_.yaw_rate_radps == 0.0 ? 0.0 : hmi_sim::invert_two_slope(p.yaw, wish_.yaw_rate_radps);
}

// The stick: deflection = input / the mapping's full-scale input, through the hand's lag.
void PilotDriver::to_stick(const hmi::PilotProfile& p, double lean_m, double twist_rad,
                           PipedJoystick& js) {
  const bool velocity = p.mapping == hmi::MappingMode::kVelocity;
  const double forward_full_scale = velocity ? p.velocity.input_max : p.tilt.input_max;
  double forward = velocity ? lean_m / forward_full_scale
                            : std::atan2(lean_m, p.pivot_height_m) / forward_full_scale;
  double twist = twist_rad / p.yaw.input_max;
  model_->limit_and_perturb(forward, twist);
  const double a = kHmiPeriodS / (params_.hand_lag_s + kHmiPeriodS);
  stick_forward_ += a * (forward - stick_forward_);
  stick_twist_ += a * (twist - stick_twist_);
  js.deflect(stick_forward_, stick_twist_);
}

void PilotDriver::step(double run_t_s, const robot::sim::Plant& plant, LockStepHmi& hmi) {
  if (!model_ || spec_.stand_still_s > 0.0) return;
  if (spec_.lean_offset) {
    model_->set_lean_offset_m(spec_.lean_offset(run_t_s, hmi.output().pipeline.actuator_force_n));
  }
  const robot::sim::PlantState truth = plant.state();
  wish_ = model_->step(
      {run_t_s, truth.pos_x_m, truth.pos_y_m, truth.yaw_rad, truth.xd_mps, truth.yaw_rate_radps});
  const hmi::PilotProfile& p = hmi.profile();
  double lean_m = 0.0, twist_rad = 0.0;
  invert_mapping(p, lean_m, twist_rad);
  if (PipedJoystick* js = hmi.joystick()) {
    to_stick(p, lean_m, twist_rad, *js);
  } else {
    model_->limit_and_perturb(lean_m, twist_rad);
    hmi.pilot_body().set_target_override({lean_m, twist_rad, true});
  }
}

}  // namespace satyrr::experiment
