#include "satyrr/robot/sim/sim_devices.hpp"

#include <cmath>

namespace satyrr::robot::sim {

SimMotorSet::SimMotorSet(Plant& plant) : plant_(plant) {
  const SimConfig& c = plant.config();
  wheel_step_rad_ =
      2.0 * M_PI / (c.encoder_counts_per_rev * (c.encoder_on_rotor ? c.plant.gear_ratio : 1.0));
}

void SimMotorSet::disable() noexcept {
  plant_.set_motor_commands(MotorSetCommand{});
  enabled_ = false;
}

DeviceStatus SimMotorSet::cycle(const MotorSetCommand& command, std::int64_t now_mono_ns,
                                MotorSetReading& reading) noexcept {
  plant_.set_motor_commands(enabled_ ? command : MotorSetCommand{});
  const JointStates joints = plant_.joint_states();
  for (std::size_t i = 0; i < kMotorCount; ++i) {
    MotorReading& m = reading.motors[i];
    m.position_rad = quantise(joints[i].position_rad, wheel_step_rad_);
    m.velocity_radps = joints[i].velocity_radps;
    m.torque_nm = joints[i].torque_nm;
    m.stamp_mono_ns = now_mono_ns;
    m.fresh = enabled_;
    reading.motor_faults[i] = enabled_ ? kMotorFaultNone : kMotorFaultNotEnabled;
  }
  reading.bus_faults = kBusFaultNone;
  return enabled_ ? DeviceStatus::kOk : DeviceStatus::kDegraded;
}

SimImu::SimImu(const SimConfig& config)
    : rng_(config.seed),
      pitch_noise_(0.0, config.imu_pitch_noise_rad),
      rate_noise_(0.0, config.imu_rate_noise_radps) {}

void SimImu::sample(const PlantState& truth, std::int64_t stamp_mono_ns) noexcept {
  held_.pitch_rad = truth.pitch_rad + pitch_noise_(rng_);
  held_.pitch_rate_radps = truth.pitch_rate_radps + rate_noise_(rng_);
  held_.yaw_rate_radps = truth.yaw_rate_radps + rate_noise_(rng_);
  held_.roll_rad = 0.0;
  held_.sample_stamp_mono_ns = stamp_mono_ns;
  ++held_.sample_count;
  held_.valid = true;
}

DeviceStatus SimImu::poll(std::int64_t /*now_mono_ns*/, ImuSample& latest) noexcept {
  if (!held_.valid) return DeviceStatus::kDegraded;
  latest = held_;
  return DeviceStatus::kOk;
}

}  // namespace satyrr::robot::sim
