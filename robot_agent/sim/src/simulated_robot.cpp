#include "satyrr/robot/sim/simulated_robot.hpp"

#include <cmath>
#include <stdexcept>

#include "satyrr/robot/sim/analytic_plant.hpp"

namespace satyrr::robot::sim {

namespace {
std::unique_ptr<Plant> analytic_plant(const SimConfig& config) {
  if (config.backend != PlantBackend::kAnalytic) {
    throw std::invalid_argument(
        "SimulatedRobot(config): the MuJoCo plant is built by satyrr::robot_sim_mujoco's "
        "make_plant() and handed in");
  }
  return std::make_unique<AnalyticPlant>(config);
}
std::unique_ptr<Plant> not_null(std::unique_ptr<Plant> plant) {
  if (!plant) throw std::invalid_argument("SimulatedRobot: no plant");
  return plant;
}
}  // namespace

SimulatedRobot::SimulatedRobot(const SimConfig& config, std::int64_t origin_mono_ns)
    : SimulatedRobot(analytic_plant(config), origin_mono_ns) {}

SimulatedRobot::SimulatedRobot(std::unique_ptr<Plant> plant, std::int64_t origin_mono_ns)
    : plant_(not_null(std::move(plant))),
      motors_(*plant_),
      imu_(plant_->config()),
      origin_mono_ns_(origin_mono_ns),
      imu_period_ns_(static_cast<std::int64_t>(std::llround(1e9 / plant_->config().imu_rate_hz))) {
  imu_.sample(plant_->state(), origin_mono_ns_);  // the IMU has a sample at start
  next_imu_ns_ = imu_period_ns_;
}

void SimulatedRobot::tick(double period_s) noexcept {
  tick_ns(static_cast<std::int64_t>(std::llround(period_s * 1e9)));
}

void SimulatedRobot::tick_ns(std::int64_t period_ns) noexcept {
  const std::int64_t end_ns = plant_->time_ns() + period_ns;
  while (next_imu_ns_ <= end_ns) {
    plant_->advance(next_imu_ns_ - plant_->time_ns());
    imu_.sample(plant_->state(), origin_mono_ns_ + next_imu_ns_);
    next_imu_ns_ += imu_period_ns_;
  }
  plant_->advance(end_ns - plant_->time_ns());
}

}  // namespace satyrr::robot::sim
