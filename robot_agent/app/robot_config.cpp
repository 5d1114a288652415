#include "robot_config.hpp"

#include <cmath>
#include <filesystem>

#include "satyrr/agent/security_gate.hpp"
#include "satyrr/robot/control/control_config_yaml.hpp"
#include "satyrr/robot/control/robot_model_yaml.hpp"
#include "satyrr/robot/safety/safety_config_yaml.hpp"
#include "satyrr/robot/sim/sim_config_yaml.hpp"
#include "satyrr/robot_sim_io/sim_bus_config_yaml.hpp"

namespace satyrr::robot {

RobotAgentConfig load_robot_agent_config(const std::string& path,
                                         const std::vector<std::string>& overrides) {
  auto root = config::ConfigSection::load_file(path, overrides);
  RobotAgentConfig c;
  c.base = agent::parse_agent_base_config(root, 833.0);

  std::filesystem::path model_path(root.string("model_file", "robot_model.yaml"));
  if (model_path.is_relative())
    model_path = std::filesystem::path(agent::config_dir_of(path)) / model_path;
  c.model_file = model_path.lexically_normal().string();
  auto model_root = config::ConfigSection::load_file(c.model_file);
  c.model = control::parse_robot_model(model_root.section("model"));
  c.control = control::parse_control_config(model_root.section("control"), c.model);
  c.sim = sim::parse_sim_config(model_root.section("sim"), c.model);
  model_root.finish();
  if (std::abs(c.control.loop_period_s * c.base.loop.rate_hz - 1.0) > 1e-3) {
    root.section("loop").fail("rate_hz", "must equal control.loop_rate_hz of " + c.model_file +
                                             " (the gain is discretised at that period)");
  }

  auto devices = root.section("devices");
  c.devices.sim_lock_step =
      devices.choice("sim_time", "lock_step", {"lock_step", "real_time"}) == "lock_step";
  c.devices.local_estop_file = devices.string("local_estop_file", "");
  // The simulated robot's plant: analytic (fast, wheels never slip) or mujoco (contacts).
  const bool mujoco = devices.choice("sim_plant", "analytic", {"analytic", "mujoco"}) == "mujoco";
  c.sim.backend = mujoco ? sim::PlantBackend::kMujoco : sim::PlantBackend::kAnalytic;
  auto inject = devices.section("inject");
  const std::string motor = inject.choice(
      "silent_motor", "none", {"none", "hip_left", "hip_right", "wheel_left", "wheel_right"});
  c.devices.inject_silent_motor = motor == "hip_left"      ? 0
                                  : motor == "hip_right"   ? 1
                                  : motor == "wheel_left"  ? 2
                                  : motor == "wheel_right" ? 3
                                                           : -1;
  c.devices.inject_silent_after_s =
      inject.number("silent_after_s", -1.0, config::Range::closed(-1.0, 3600.0));
  c.devices.inject_imu_stop_after_s =
      inject.number("imu_stop_after_s", -1.0, config::Range::closed(-1.0, 3600.0));
  c.devices.inject_push_n = inject.number("push_n", 0.0, config::Range::closed(-200.0, 200.0));
  c.devices.inject_push_after_s =
      inject.number("push_after_s", -1.0, config::Range::closed(-1.0, 3600.0));
  c.devices.inject_push_duration_s =
      inject.number("push_duration_s", 0.5, config::Range::closed(0.0, 3600.0));
  c.devices.inject_push_period_s =
      inject.number("push_period_s", 0.0, config::Range::closed(0.0, 3600.0));
  if (c.devices.inject_push_period_s > 0.0 &&
      c.devices.inject_push_period_s <= c.devices.inject_push_duration_s) {
    inject.fail("push_period_s", "must exceed push_duration_s (or be 0: once)");
  }
  inject.finish();
  devices.finish();
  c.io = robot_io::parse_robot_io_config(root.section("io"));
  c.sim_bus = robot_sim_io::parse_sim_bus_config(root.section("sim_bus"));
  const bool sim_devices = c.io.motors_backend != robot_io::DeviceBackend::kReal &&
                           c.io.imu.backend != robot_io::DeviceBackend::kReal;
  if ((c.devices.inject_silent_motor >= 0 || c.devices.inject_imu_stop_after_s >= 0.0 ||
       c.devices.inject_push_after_s >= 0.0) &&
      !sim_devices) {
    root.section("devices").section("inject").fail(
        "", "fault injection needs simulated motors and IMU");
  }
  if (c.devices.inject_silent_motor >= 0 &&
      c.io.motors_backend != robot_io::DeviceBackend::kSimCan) {
    root.section("devices").section("inject").fail(
        "silent_motor", "a silent motor needs io.motors.backend: sim_can");
  }
  c.safety = safety::parse_safety_config(root.section("safety"));
  auto ff = root.section("force_feedback");
  c.force_feedback.enabled = ff.boolean("enabled", c.force_feedback.enabled);
  c.force_feedback.rate_hz =
      ff.number("rate_hz", c.force_feedback.rate_hz, config::Range::closed(200.0, 10000.0));
  if (c.force_feedback.rate_hz > c.base.loop.rate_hz)
    ff.fail("rate_hz", "must not exceed loop.rate_hz");
  ff.finish();
  // One speed cap per concern: the top speed is the model file's, the supervisor only lowers
  // it (DEGRADED) and rejects absurd commands above it.
  const double top_mps = c.control.reference.top_speed_mps;
  if (c.safety.degraded_speed_cap_mps > top_mps) {
    root.section("safety").fail(
        "degraded_speed_cap_mps",
        "must not exceed control.reference.top_speed_mps of " + c.model_file);
  }
  if (c.safety.command_limits.forward_velocity_mps < top_mps) {
    root.section("safety")
        .section("command_limits")
        .fail("forward_velocity_mps",
              "must not be below control.reference.top_speed_mps of " + c.model_file);
  }
  std::string real_devices;
  if (c.io.motors_backend == robot_io::DeviceBackend::kReal) real_devices = "motors";
  if (c.io.imu.backend == robot_io::DeviceBackend::kReal)
    real_devices += real_devices.empty() ? "IMU" : " and IMU";
  agent::enforce_security(root, c.base, real_devices);
  // Restart is not re-enable: real motors balance only on the operator's explicit enable.
  if (c.io.motors_backend == robot_io::DeviceBackend::kReal &&
      c.safety.balance_start == safety::BalanceStart::kAutomatic) {
    root.section("safety").fail("balance_start",
                                "automatic is refused with real motors (io.motors.backend: real): "
                                "balancing starts only on the operator's enable (operator_enable)");
  }
  // A simulation-only option: a config with any real device refuses the MuJoCo plant (it would
  // simulate a robot other than the one the real devices measure).
  if (c.sim.backend == sim::PlantBackend::kMujoco && !real_devices.empty()) {
    root.section("devices").fail("sim_plant", "mujoco is refused with real devices (" +
                                                  real_devices +
                                                  "): the MuJoCo plant is simulation only");
  }
  root.finish();
  return c;
}

}  // namespace satyrr::robot
