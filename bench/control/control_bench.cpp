// Prints (1) the time of one BalanceController::step (estimate + reference + LQR + PD +
// limits), p50/p99/max in ns over many steps of a closed-loop run, and (2) the lock-step
// plant simulation's speed as a multiple of real time. The loop is the agent's RobotLoop
// (ControllerCore on a direct reference, over the SimulatedRobot); the core's step and the
// plant's tick are timed by decorators. No assertions: figures only.
//   control_bench [seconds_of_simulated_time]   (default 20)
#include <time.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "satyrr/bench/closed_loop_bench.hpp"
#include "satyrr/common/histogram.hpp"
#include "satyrr/robot/control/balance_controller.hpp"
#include "satyrr/robot/loop/controller_core.hpp"
#include "satyrr/robot/loop/robot_loop.hpp"
#include "satyrr/robot/sim/simulated_robot.hpp"

namespace sc = satyrr::robot::control;
namespace ss = satyrr::robot::sim;
namespace sr = satyrr::robot;

namespace {
using satyrr::bench::mono_ns;
using satyrr::bench::TimedTickDevices;

// ControllerCore with its step timed.
class TimedControllerCore {
 public:
  explicit TimedControllerCore(const sc::ControlConfig& config) : core_(config) {}
  void step(const sr::RobotStepInput& in, sr::RobotStepOutput& out) noexcept {
    const std::int64_t t0 = mono_ns();
    core_.step(in, out);
    step_ns.record(mono_ns() - t0);
  }
  void set_reference(const sc::ReferenceCommand& r) noexcept { core_.set_reference(r); }
  satyrr::Histogram step_ns;

 private:
  sr::ControllerCore core_;
};

}  // namespace

int main(int argc, char** argv) {
  const double sim_seconds = argc > 1 ? std::atof(argv[1]) : 20.0;
  const sc::RobotModel model;
  const sc::ControlConfig cfg = sc::default_control_config(model);
  ss::SimConfig sim_cfg = ss::default_sim_config(model);
  sim_cfg.initial_pitch_rad = 0.05;
  ss::SimulatedRobot sim(sim_cfg);
  TimedTickDevices devices(sim);
  sr::RobotLoop<TimedControllerCore> loop(devices, sr::loop_period_from_seconds(cfg.loop_period_s),
                                          cfg);
  sim.motors().enable();

  sc::ReferenceCommand ref;
  ref.valid = true;
  const auto steps = static_cast<long>(sim_seconds / cfg.loop_period_s);
  const std::int64_t wall_start = mono_ns();
  for (long i = 0; i < steps; ++i) {
    satyrr::bench::scenario_reference(static_cast<double>(i) * cfg.loop_period_s, ref);
    loop.core().set_reference(ref);
    loop.step(sim.now_mono_ns(), sim.now_mono_ns());
  }
  const double wall_s = static_cast<double>(mono_ns() - wall_start) * 1e-9;
  const double plant_s = static_cast<double>(devices.tick_total_ns) * 1e-9;
  const satyrr::Histogram& step_ns = loop.core().step_ns;
  std::printf(
      "control step (estimate+reference+LQR+PD+limits): n=%llu p50=%lld ns p99=%lld ns max=%lld "
      "ns\n",
      static_cast<unsigned long long>(step_ns.count()),
      static_cast<long long>(step_ns.quantile(0.5)), static_cast<long long>(step_ns.quantile(0.99)),
      static_cast<long long>(step_ns.max()));
  std::printf(
      "lock-step closed loop: %.1f s simulated in %.3f s wall = %.1fx real time "
      "(plant alone, %d RK4 substeps/tick: %.1fx)\n",
      sim_seconds, wall_s, sim_seconds / wall_s,
      static_cast<int>(std::ceil(cfg.loop_period_s * sim_cfg.integration_rate_hz - 1e-9)),
      sim_seconds / plant_s);
  std::printf("final state: pitch %.3f deg, x %.2f m, fallen %d\n",
              sim.truth().pitch_rad * 57.29578, sim.truth().x_m,
              loop.output().control.fallen ? 1 : 0);
  return 0;
}
