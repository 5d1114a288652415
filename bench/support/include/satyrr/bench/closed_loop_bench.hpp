#pragma once
// What the closed-loop benchmarks (control_bench, mujoco_plant_bench) share: the monotonic
// clock they time with, the SimulatedRobot as RobotLoop devices with its tick timed, and the
// reference of their common scenario (stand, drive 1 m/s, turn, back up; a 10 s cycle).
#include <time.h>

#include <cmath>
#include <cstdint>

#include "satyrr/robot/control/reference.hpp"
#include "satyrr/robot/loop_devices.hpp"
#include "satyrr/robot/sim/simulated_robot.hpp"

namespace satyrr::bench {

inline std::int64_t mono_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// The SimulatedRobot with its tick timed (tick_total_ns: the plant's share of the run).
class TimedTickDevices final : public robot::LoopDevices {
 public:
  explicit TimedTickDevices(robot::sim::SimulatedRobot& sim) : sim_(sim) {}
  robot::MotorSet& motors() override { return sim_.motors(); }
  robot::Imu& imu() override { return sim_.imu(); }
  std::int64_t device_now_mono_ns(std::int64_t now_mono_ns) const noexcept override {
    return sim_.device_now_mono_ns(now_mono_ns);
  }
  void tick(std::int64_t period_ns, std::int64_t now_mono_ns) noexcept override {
    const std::int64_t t0 = mono_ns();
    sim_.tick(period_ns, now_mono_ns);
    tick_total_ns += mono_ns() - t0;
  }
  std::int64_t tick_total_ns = 0;

 private:
  robot::sim::SimulatedRobot& sim_;
};

// The scenario's reference at time t_s: stand 2 s, 1 m/s to 6 s (turning 0.8 rad/s from 4 s),
// then back up at 0.5 m/s (turning until 8 s); repeats every 10 s.
inline void scenario_reference(double t_s, robot::control::ReferenceCommand& ref) {
  const double phase = std::fmod(t_s, 10.0);
  ref.valid = true;
  ref.setpoint.mode = phase < 2.0 ? TeleopMode::kStop : TeleopMode::kVelocity;
  ref.setpoint.forward_velocity_mps = phase < 6.0 ? 1.0 : -0.5;
  ref.setpoint.yaw_rate_radps = phase > 4.0 && phase < 8.0 ? 0.8 : 0.0;
}

}  // namespace satyrr::bench
