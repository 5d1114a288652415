#include "satyrr/robot/sim/plant.hpp"

#include <algorithm>
#include <cmath>

namespace satyrr::robot::sim {

namespace {
// Setup: a config built in code is checked like a parsed one before the plant uses it.
const SimConfig& validated(const SimConfig& c) {
  c.validate();
  return c;
}
}  // namespace

Plant::Plant(const SimConfig& config) : cfg_(validated(config)), model_(config.plant) {
  model_.body_mass_kg *= cfg_.mass_scale;
  model_.body_pitch_inertia_kgm2 *= cfg_.inertia_scale;
  model_.body_yaw_inertia_kgm2 *= cfg_.inertia_scale;
}

void Plant::reset_common() noexcept {
  time_ns_ = 0;
  queue_size_ = 0;
  applied_ = MotorSetCommand{};
  applied_torque_nm_ = {};
  peak_requested_nm_ = 0.0;
  push_n_ = 0.0;
  in_contact_ = false;
  impacts_ = 0;
  last_impact_speed_mps_ = 0.0;
  peak_impact_speed_mps_ = 0.0;
}

void Plant::set_motor_commands(const MotorSetCommand& command) noexcept {
  if (queue_size_ == kQueue) {  // full: the oldest takes effect now
    applied_ = queue_[(queue_head_ + kQueue - queue_size_) % kQueue];
    --queue_size_;
  }
  queue_[queue_head_] = command;
  queue_due_ns_[queue_head_] =
      time_ns_ + static_cast<std::int64_t>(std::llround(cfg_.actuation_delay_s * 1e9));
  queue_head_ = (queue_head_ + 1) % kQueue;
  ++queue_size_;
  apply_due_commands();
}

void Plant::set_motor_torques(const std::array<double, kMotorCount>& torque_nm) noexcept {
  MotorSetCommand c;
  for (std::size_t i = 0; i < kMotorCount; ++i) c.motors[i].torque_ff_nm = torque_nm[i];
  set_motor_commands(c);
}

void Plant::apply_due_commands() noexcept {
  while (queue_size_ > 0) {
    const std::size_t front = (queue_head_ + kQueue - queue_size_) % kQueue;
    if (queue_due_ns_[front] > time_ns_) break;
    applied_ = queue_[front];
    --queue_size_;
  }
}

double Plant::motor_torque_nm(std::size_t i, double position_rad, double velocity_radps,
                              bool record) noexcept {
  const MotorCommand& c = applied_.motors[i];
  const double w = velocity_radps;
  double t = c.kp_nm_per_rad * (c.position_rad - position_rad) +
             c.kd_nm_s_per_rad * (c.velocity_radps - w) + c.torque_ff_nm;
  if (record) peak_requested_nm_ = std::max(peak_requested_nm_, std::abs(t));
  t = std::clamp(t, -model_.motor_peak_torque_nm, model_.motor_peak_torque_nm);
  if (t * w > 0.0 && std::abs(w) > model_.motor_torque_knee_radps) {
    t *= std::clamp((model_.motor_max_speed_radps - std::abs(w)) /
                        (model_.motor_max_speed_radps - model_.motor_torque_knee_radps),
                    0.0, 1.0);
  }
  return t;
}

double Plant::wheel_friction_nm(double w) const noexcept {
  return -cfg_.wheel_viscous_friction_nm_s_per_rad * w -
         cfg_.wheel_coulomb_friction_nm * std::tanh(w / 0.01);
}

void Plant::note_ground_contact(bool touching, double body_com_speed_mps) noexcept {
  if (touching && !in_contact_) {
    last_impact_speed_mps_ = body_com_speed_mps;
    peak_impact_speed_mps_ = std::max(peak_impact_speed_mps_, body_com_speed_mps);
    ++impacts_;
  }
  in_contact_ = touching;
}

}  // namespace satyrr::robot::sim
