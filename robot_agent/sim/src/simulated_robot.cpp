#include "satyrr/robot/sim/simulated_robot.hpp"

#include <cmath>

namespace satyrr::robot::sim {

SimulatedRobot::SimulatedRobot(const SimConfig& config, std::int64_t origin_mono_ns)
    : plant_(config),
      motors_(plant_),
      imu_(config),
      origin_mono_ns_(origin_mono_ns),
      imu_period_ns_(static_cast<std::int64_t>(std::llround(1e9 / config.imu_rate_hz))) {
  imu_.sample(plant_.state(), origin_mono_ns_);  // the IMU has a sample at start
  next_imu_ns_ = imu_period_ns_;
}

void SimulatedRobot::tick(double period_s) noexcept {
  tick_ns(static_cast<std::int64_t>(std::llround(period_s * 1e9)));
}

void SimulatedRobot::tick_ns(std::int64_t period_ns) noexcept {
  const std::int64_t end_ns = plant_.time_ns() + period_ns;
  while (next_imu_ns_ <= end_ns) {
    plant_.advance(next_imu_ns_ - plant_.time_ns());
    imu_.sample(plant_.state(), origin_mono_ns_ + next_imu_ns_);
    next_imu_ns_ += imu_period_ns_;
  }
  plant_.advance(end_ns - plant_.time_ns());
}

}  // namespace satyrr::robot::sim
