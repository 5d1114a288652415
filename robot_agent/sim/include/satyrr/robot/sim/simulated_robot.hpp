#pragma once
// SimulatedRobot: owns the plant and its direct device backends; the physics advances only
// in tick(), so the caller decides the time base.
//
//   SimulatedRobot sim(parse_sim_config(root.section("sim"), model), origin_mono_ns);
//   MotorSet& motors = sim.motors();  Imu& imu = sim.imu();
//   loop:  now = lock-step ? sim.now_mono_ns() : clock now
//          motors.cycle(cmd, now, reading); imu.poll(now, sample);
//          controller.step(...);  cmd = out.command;
//          sim.tick(period_s)          // lock-step: exactly the loop period
//                                      // real time: the measured time since the last tick
// Lock-step is deterministic (fixed seed, integer-ns time, no clocks or threads): the same
// inputs give bit-identical runs, independent of how busy the machine is. IMU samples are
// taken inside tick() at exact multiples of 1 / imu_rate_hz.
// Time: now_mono_ns() = origin_mono_ns + plant time. Other backends (frame-level CAN
// motors) drive plant() directly and use imu() / tick() unchanged.
// As LoopDevices (RobotLoop's devices) it is lock-step: the device clock is plant time and
// each step advances the plant by exactly the loop period.
// The plant: SimulatedRobot(config) makes the AnalyticPlant (and refuses config.backend
// mujoco: that plant is built by satyrr::robot_sim_mujoco's make_plant(), then handed in).
#include <cstdint>
#include <memory>

#include "satyrr/robot/loop_devices.hpp"
#include "satyrr/robot/sim/plant.hpp"
#include "satyrr/robot/sim/sim_devices.hpp"

namespace satyrr::robot::sim {

class SimulatedRobot final : public LoopDevices {
 public:
  // Throws std::invalid_argument for config.backend other than analytic.
  explicit SimulatedRobot(const SimConfig& config, std::int64_t origin_mono_ns = 0);
  // Any plant (not null); its config() sets the devices' encoders and IMU.
  explicit SimulatedRobot(std::unique_ptr<Plant> plant, std::int64_t origin_mono_ns = 0);
  SimulatedRobot(const SimulatedRobot&) = delete;
  SimulatedRobot& operator=(const SimulatedRobot&) = delete;

  void tick(double period_s) noexcept;
  void tick_ns(std::int64_t period_ns) noexcept;

  MotorSet& motors() override { return motors_; }
  Imu& imu() override { return imu_; }
  std::int64_t device_now_mono_ns(std::int64_t /*now_mono_ns*/) const noexcept override {
    return now_mono_ns();
  }
  void tick(std::int64_t period_ns, std::int64_t /*now_mono_ns*/) noexcept override {
    tick_ns(period_ns);
  }
  Plant& plant() { return *plant_; }
  const Plant& plant() const { return *plant_; }
  PlantState truth() const { return plant_->state(); }
  std::int64_t now_mono_ns() const { return origin_mono_ns_ + plant_->time_ns(); }

 private:
  std::unique_ptr<Plant> plant_;
  SimMotorSet motors_;
  SimImu imu_;
  std::int64_t origin_mono_ns_;
  std::int64_t imu_period_ns_;
  std::int64_t next_imu_ns_ = 0;  // plant time of the next IMU sample
};

}  // namespace satyrr::robot::sim
