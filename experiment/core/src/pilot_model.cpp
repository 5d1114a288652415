#include "satyrr/experiment/pilot_model.hpp"

#include <algorithm>
#include <cmath>

#include "satyrr/common/field_check.hpp"

namespace satyrr::experiment {

void PilotParams::validate() const { fields::validate_fields(*this, FieldCheck("pilot")); }

PilotParams vary_for_run(const PilotParams& p, std::uint64_t seed) {
  std::mt19937_64 rng(seed ^ 0x9E3779B97F4A7C15ULL);
  std::uniform_real_distribution<double> u(1.0 - p.variability, 1.0 + p.variability);
  PilotParams r = p;
  r.perception_delay_s *= u(rng);
  r.planner.lateral_accel_mps2 *= u(rng);
  r.planner.cruise_speed_mps *= std::min(1.0, u(rng));
  r.planner.gate_offset_m *= u(rng);
  r.start_delay_s += u(rng) - 1.0;  // +-variability seconds: the start's timing
  return r;
}

PilotModel::PilotModel(const Course& course, const PilotParams& params, double go_s,
                       std::uint64_t seed)
    : p_(params), planner_(course, params.planner), go_s_(go_s), rng_(seed) {
  p_.validate();
}

const PilotWish& PilotModel::step(const SeenRobot& truth) noexcept {
  history_[head_] = truth;
  head_ = (head_ + 1) % kHistory;
  size_ = std::min(size_ + 1, kHistory);
  // The newest sample at least perception_delay_s old (else the oldest kept).
  std::size_t back = 0;
  while (back + 1 < size_ && truth.t_s - history_[(head_ + kHistory - 1 - back) % kHistory].t_s <
                                 p_.perception_delay_s) {
    ++back;
  }
  SeenRobot seen = history_[(head_ + kHistory - 1 - back) % kHistory];
  seen.x_m += p_.pose_noise_m * unit_(rng_);
  seen.y_m += p_.pose_noise_m * unit_(rng_);
  seen.yaw_rad += p_.yaw_noise_rad * unit_(rng_);
  wish_.seen = seen;
  wish_.seen_speed_mps = seen.speed_mps;
  wish_.go = truth.t_s >= go_s_ + p_.start_delay_s;
  if (!wish_.go) {
    wish_.speed_mps = 0.0;
    wish_.yaw_rate_radps = 0.0;
    wish_.past_line = false;
    return wish_;
  }
  // Extrapolate along the seen motion (an arc) over the prediction horizon.
  PlannerPose pose{seen.x_m, seen.y_m, seen.yaw_rad};
  constexpr int kSteps = 10;
  const double h = p_.prediction_s / kSteps;
  for (int i = 0; i < kSteps; ++i) {
    pose.x_m += seen.speed_mps * std::cos(pose.yaw_rad) * h;
    pose.y_m += seen.speed_mps * std::sin(pose.yaw_rad) * h;
    pose.yaw_rad += seen.yaw_rate_radps * h;
  }
  const PlanOutput o = planner_.plan(pose);
  wish_.past_line = o.past_line;
  wish_.speed_mps = o.speed_mps;
  wish_.yaw_rate_radps = o.yaw_rate_radps;
  return wish_;
}

void PilotModel::limit_and_perturb(double& lean_m, double& twist_rad) noexcept {
  lean_m = std::clamp(lean_m + p_.lean_noise_m * unit_(rng_) + lean_offset_m_, -p_.max_lean_m,
                      p_.max_lean_m);
  twist_rad =
      std::clamp(twist_rad + p_.twist_noise_rad * unit_(rng_), -p_.max_twist_rad, p_.max_twist_rad);
}

}  // namespace satyrr::experiment
