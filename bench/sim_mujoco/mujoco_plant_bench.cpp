// Prints the real-time factor (simulated seconds per wall second, one core: everything runs on
// the calling thread) of the analytic and the MuJoCo plant at two MuJoCo steps, under the
// agent's RobotLoop (ControllerCore on a direct reference) at 833 Hz: the plant's ticks alone
// and the whole loop step, plus MuJoCo steps per second. Then what only MuJoCo shows: wheel
// slip against the tyre friction (a 1.4 m/s start and stop: odometry r (psi + theta) against
// the true axle travel, and whether the robot fell). No assertions: figures only.
//   mujoco_plant_bench [seconds_of_simulated_time]   (default 20)
//   mujoco_plant_bench --print-mjcf                  the MJCF for the default model (the text
//                                                    of robot_agent/sim_mujoco/model/satyrr.xml)
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "satyrr/bench/closed_loop_bench.hpp"
#include "satyrr/common/config_reader.hpp"
#include "satyrr/robot/control/control_config_yaml.hpp"
#include "satyrr/robot/control/robot_model_yaml.hpp"
#include "satyrr/robot/loop/controller_core.hpp"
#include "satyrr/robot/loop/robot_loop.hpp"
#include "satyrr/robot/sim/sim_config_yaml.hpp"
#include "satyrr/robot/sim/simulated_robot.hpp"
#include "satyrr/robot/sim_mujoco/make_plant.hpp"
#include "satyrr/robot/sim_mujoco/mjcf.hpp"
#include "satyrr/robot/sim_mujoco/mujoco_plant.hpp"

namespace sc = satyrr::robot::control;
namespace ss = satyrr::robot::sim;
namespace sr = satyrr::robot;

namespace {
using satyrr::bench::mono_ns;
using satyrr::bench::TimedTickDevices;

void run(const char* label, const ss::SimConfig& sim_cfg, const sc::ControlConfig& cfg,
         double sim_seconds) {
  ss::SimulatedRobot sim(satyrr::robot::sim_mujoco::make_plant(sim_cfg));
  TimedTickDevices devices(sim);
  sr::RobotLoop<sr::ControllerCore> loop(devices, sr::loop_period_from_seconds(cfg.loop_period_s),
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
  const double simulated_s = sim.plant().time_s();
  const auto* mujoco = dynamic_cast<const satyrr::robot::sim_mujoco::MujocoPlant*>(&sim.plant());
  std::printf("%-22s plant %7.1fx real time, whole loop %7.1fx", label, simulated_s / plant_s,
              simulated_s / wall_s);
  if (mujoco) {
    std::printf(", %.0f MuJoCo steps/s, %d warnings",
                static_cast<double>(mujoco->steps()) / plant_s, mujoco->mujoco_warnings());
  }
  std::printf("  (pitch %.3f rad, x %.2f m at %.0f s)\n", sim.truth().pitch_rad, sim.truth().x_m,
              simulated_s);
}
// 1 s standing, 3 s at 1.4 m/s, 3 s stopping, on the MuJoCo plant with this tyre friction.
void slip_run(ss::SimConfig sim_cfg, const sc::ControlConfig& cfg, double tyre_friction) {
  sim_cfg.backend = ss::PlantBackend::kMujoco;
  sim_cfg.mujoco.tyre_friction = tyre_friction;
  ss::SimulatedRobot sim(satyrr::robot::sim_mujoco::make_plant(sim_cfg));
  sr::RobotLoop<sr::ControllerCore> loop(sim, sr::loop_period_from_seconds(cfg.loop_period_s), cfg);
  sim.motors().enable();
  const auto& mujoco = dynamic_cast<const satyrr::robot::sim_mujoco::MujocoPlant&>(sim.plant());
  sc::ReferenceCommand ref;
  ref.valid = true;
  double worst_odometry_m = 0.0, worst_slip_mps = 0.0, max_pitch_rad = 0.0;
  bool fell = false;
  for (long i = 0; i < static_cast<long>(7.0 / cfg.loop_period_s); ++i) {
    const double t = static_cast<double>(i) * cfg.loop_period_s;
    ref.setpoint.mode = t < 1.0 ? satyrr::TeleopMode::kStop : satyrr::TeleopMode::kVelocity;
    ref.setpoint.forward_velocity_mps = t < 4.0 ? 1.4 : 0.0;
    loop.core().set_reference(ref);
    loop.step(sim.now_mono_ns(), sim.now_mono_ns());
    const auto j = sim.plant().joint_states();
    const ss::PlantState p = sim.truth();
    const double psi = 0.5 * (j[sr::index(sr::Motor::kWheelLeft)].position_rad +
                              j[sr::index(sr::Motor::kWheelRight)].position_rad);
    const double odometry_m = sim.plant().model().wheel_radius_m * (psi + p.pitch_rad);
    worst_odometry_m = std::max(worst_odometry_m, std::abs(odometry_m - p.x_m));
    for (const double slip : mujoco.tyre_slip_mps())
      worst_slip_mps = std::max(worst_slip_mps, std::abs(slip));
    max_pitch_rad = std::max(max_pitch_rad, std::abs(p.pitch_rad));
    fell = fell || loop.output().control.fallen;
  }
  std::printf(
      "tyre friction %4.2f: |odometry - truth| max %.4f m, tyre slip max %.3f m/s, "
      "|pitch| max %5.1f deg, %s\n",
      tyre_friction, worst_odometry_m, worst_slip_mps, max_pitch_rad * 180.0 / M_PI,
      fell ? "FELL" : "upright");
}
}  // namespace

int main(int argc, char** argv) {
  auto root = satyrr::config::ConfigSection::load_file(SATYRR_ROBOT_MODEL_YAML);
  const sc::RobotModel model = sc::parse_robot_model(root.section("model"));
  const sc::ControlConfig cfg = sc::parse_control_config(root.section("control"), model);
  ss::SimConfig sim_cfg = ss::parse_sim_config(root.section("sim"), model);
  if (argc > 1 && std::strcmp(argv[1], "--print-mjcf") == 0) {
    sim_cfg.backend = ss::PlantBackend::kMujoco;
    const satyrr::robot::sim_mujoco::MujocoPlant plant(sim_cfg);
    std::fputs(satyrr::robot::sim_mujoco::satyrr_mjcf(plant.model(), sim_cfg).c_str(), stdout);
    return 0;
  }
  const double sim_seconds = argc > 1 ? std::atof(argv[1]) : 20.0;
  std::printf("%.0f s simulated at %.0f Hz, one core\n", sim_seconds, 1.0 / cfg.loop_period_s);
  char label[64];
  std::snprintf(label, sizeof label, "analytic RK4 %.0f Hz", sim_cfg.integration_rate_hz);
  run(label, sim_cfg, cfg, sim_seconds);
  sim_cfg.backend = ss::PlantBackend::kMujoco;
  for (const double step_s : {0.0005, 0.00025}) {
    sim_cfg.mujoco.timestep_s = step_s;
    std::snprintf(label, sizeof label, "mujoco %.2f ms", step_s * 1e3);
    run(label, sim_cfg, cfg, sim_seconds);
  }
  std::printf(
      "wheel slip, MuJoCo 0.50 ms, 1.4 m/s start and stop (ControllerCore, no supervisor)\n");
  sim_cfg.mujoco.timestep_s = 0.0005;
  for (const double mu : {0.9, 0.5, 0.3, 0.2, 0.15, 0.1, 0.05}) slip_run(sim_cfg, cfg, mu);
  return 0;
}
