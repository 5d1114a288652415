// Prints (1) the time of one BalanceController::step (estimate + reference + LQR + PD +
// limits), p50/p99/max in ns over many steps of a closed-loop run, and (2) the lock-step
// plant simulation's speed as a multiple of real time. No assertions: figures only.
//   control_bench [seconds_of_simulated_time]   (default 20)
#include <time.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "satyrr/common/histogram.hpp"
#include "satyrr/robot/control/balance_controller.hpp"
#include "satyrr/robot/sim/simulated_robot.hpp"

namespace sc = satyrr::robot::control;
namespace ss = satyrr::robot::sim;

namespace {
std::int64_t mono_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}
}  // namespace

int main(int argc, char** argv) {
  const double sim_seconds = argc > 1 ? std::atof(argv[1]) : 20.0;
  const sc::RobotModel model;
  const sc::ControlConfig cfg = sc::default_control_config(model);
  ss::SimConfig sim_cfg = ss::default_sim_config(model);
  sim_cfg.initial_pitch_rad = 0.05;
  ss::SimulatedRobot sim(sim_cfg);
  sc::BalanceController ctl(cfg);
  sim.motors().enable();

  satyrr::Histogram step_ns;
  std::int64_t tick_total_ns = 0;
  satyrr::robot::MotorSetCommand cmd{};
  satyrr::robot::MotorSetReading reading{};
  satyrr::robot::ImuSample imu{};
  sc::ControlOutput out{};
  sc::ReferenceCommand ref;
  ref.valid = true;
  const auto steps = static_cast<long>(sim_seconds / cfg.loop_period_s);
  const std::int64_t wall_start = mono_ns();
  for (long i = 0; i < steps; ++i) {
    // A varied scenario: stand, drive, turn, stop.
    const double t = static_cast<double>(i) * cfg.loop_period_s;
    const double phase = std::fmod(t, 10.0);
    ref.mode = phase < 2.0 ? sc::ReferenceMode::kStop : sc::ReferenceMode::kVelocity;
    ref.forward_velocity_mps = phase < 6.0 ? 1.0 : -0.5;
    ref.yaw_rate_radps = phase > 4.0 && phase < 8.0 ? 0.8 : 0.0;
    const std::int64_t now = sim.now_mono_ns();
    sim.motors().cycle(cmd, now, reading);
    sim.imu().poll(now, imu);
    const sc::ControlInput in{reading, imu, ref, now, cfg.loop_period_s};
    const std::int64_t t0 = mono_ns();
    ctl.step(in, out);
    const std::int64_t t1 = mono_ns();
    cmd = out.command;
    sim.tick(cfg.loop_period_s);
    const std::int64_t t2 = mono_ns();
    step_ns.record(t1 - t0);
    tick_total_ns += t2 - t1;
  }
  const double wall_s = static_cast<double>(mono_ns() - wall_start) * 1e-9;
  const double plant_s = static_cast<double>(tick_total_ns) * 1e-9;
  std::printf("control step (estimate+reference+LQR+PD+limits): n=%llu p50=%lld ns p99=%lld ns max=%lld ns\n",
              static_cast<unsigned long long>(step_ns.count()), static_cast<long long>(step_ns.quantile(0.5)),
              static_cast<long long>(step_ns.quantile(0.99)), static_cast<long long>(step_ns.max()));
  std::printf("lock-step closed loop: %.1f s simulated in %.3f s wall = %.1fx real time "
              "(plant alone, %d RK4 substeps/tick: %.1fx)\n",
              sim_seconds, wall_s, sim_seconds / wall_s,
              static_cast<int>(std::ceil(cfg.loop_period_s * sim_cfg.integration_rate_hz - 1e-9)),
              sim_seconds / plant_s);
  std::printf("final state: pitch %.3f deg, x %.2f m, fallen %d\n", sim.truth().pitch_rad * 57.29578,
              sim.truth().x_m, out.status.fallen ? 1 : 0);
  return 0;
}
