#pragma once
// The direct simulated backends of the robot's device interfaces: thin layers over Plant.
//
// SimMotorSet::cycle(): hands the command to the plant (Plant::set_motor_commands) and
//   answers with the plant's joint states at this instant, positions quantised to the
//   encoder (counts_per_rev, on the rotor: / gear ratio). Like a Mini Cheetah, a motor that
//   is not enabled applies no torque and reports kMotorFaultNotEnabled.
// SimImu::poll(): the newest 200 Hz sample (pitch, pitch rate, yaw rate with seeded white
//   noise), stamped with the instant it was taken; SimulatedRobot::tick takes the samples.
#include <cstdint>
#include <random>

#include "satyrr/robot/imu.hpp"
#include "satyrr/robot/motor_set.hpp"
#include "satyrr/robot/sim/plant.hpp"

namespace satyrr::robot::sim {

class SimMotorSet final : public MotorSet {
 public:
  explicit SimMotorSet(Plant& plant);
  void enable() override { enabled_ = true; }
  void disable() noexcept override;
  DeviceStatus cycle(const MotorSetCommand& command, std::int64_t now_mono_ns,
                     MotorSetReading& reading) noexcept override;
  bool enabled() const { return enabled_; }

 private:
  Plant& plant_;
  double wheel_step_rad_ = 0.0;  // encoder resolution at the output
  bool enabled_ = false;
};

class SimImu final : public Imu {
 public:
  explicit SimImu(const SimConfig& config);
  DeviceStatus poll(std::int64_t now_mono_ns, ImuSample& latest) noexcept override;
  // Takes a sample of the true state at stamp_mono_ns (called by SimulatedRobot::tick).
  void sample(const PlantState& truth, std::int64_t stamp_mono_ns) noexcept;

 private:
  std::mt19937_64 rng_;
  std::normal_distribution<double> pitch_noise_;
  std::normal_distribution<double> rate_noise_;
  ImuSample held_{};
};

// Encoder quantisation: nearest multiple of step.
inline double quantise(double angle_rad, double step_rad) {
  return step_rad * static_cast<double>(static_cast<std::int64_t>(angle_rad / step_rad +
                                                                  (angle_rad >= 0 ? 0.5 : -0.5)));
}

}  // namespace satyrr::robot::sim
