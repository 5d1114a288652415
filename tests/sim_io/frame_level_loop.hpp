#pragma once
// Test harness: BalanceController on the lock-step SimulatedRobot with every device
// simulated at the frame level (FrameLevelSimDevices), configured from the deployed
// deploy/config/robot_model.yaml and robot_io.yaml, run by the agent's own loop (RobotLoop
// with ControllerCore: a direct reference, no safety supervisor).
#include <algorithm>
#include <cmath>

#include "satyrr/common/config_reader.hpp"
#include "satyrr/robot/control/balance_controller.hpp"
#include "satyrr/robot/control/control_config_yaml.hpp"
#include "satyrr/robot/control/robot_model_yaml.hpp"
#include "satyrr/robot/loop/controller_core.hpp"
#include "satyrr/robot/loop/robot_loop.hpp"
#include "satyrr/robot/sim/sim_config_yaml.hpp"
#include "satyrr/robot_io/robot_io_config.hpp"
#include "satyrr/robot_sim_io/frame_level_sim_devices.hpp"

namespace satyrr::test {

namespace sc = robot::control;
namespace ss = robot::sim;
namespace rio = robot_io;
namespace sio = robot_sim_io;

struct DeployedConfigs {
  sc::ControlConfig control;
  ss::SimConfig sim;
  rio::RobotIoConfig io;
};

// The deployed files. The wheels get the position range of a wheel firmware build
// (+-95.5 rad, as robot.yaml); wide_wheel_range false keeps robot_io.yaml's stock +-12.5 rad,
// where the reply wraps (or saturates) every 12.5 rad x 0.06 m = 0.75 m of travel
// (wheel_range_drive_test).
inline DeployedConfigs deployed_configs(bool wide_wheel_range = true) {
  auto root = config::ConfigSection::load_file(SATYRR_ROBOT_MODEL_YAML);
  const sc::RobotModel model = sc::parse_robot_model(root.section("model"));
  DeployedConfigs c{
      sc::parse_control_config(root.section("control"), model),
      ss::parse_sim_config(root.section("sim"), model),
      rio::parse_robot_io_config(config::ConfigSection::load_file(SATYRR_ROBOT_IO_YAML))};
  if (wide_wheel_range) {
    for (auto m : {robot::Motor::kWheelLeft, robot::Motor::kWheelRight}) {
      c.io.motors.motors[robot::index(m)].ranges.position_max_rad = 95.5;
    }
  }
  return c;
}

inline sc::ReferenceCommand velocity(double v_mps) {
  sc::ReferenceCommand c;
  c.setpoint.mode = v_mps == 0.0 ? TeleopMode::kStop : TeleopMode::kVelocity;
  c.setpoint.forward_velocity_mps = v_mps;
  c.valid = true;
  return c;
}

// The frame-level devices, checking every motor cycle for "one command, at most one reply
// per motor".
class FrameCheckedDevices final : public robot::LoopDevices {
 public:
  explicit FrameCheckedDevices(sio::FrameLevelSimDevices& dev) : dev_(dev), motors_(dev) {}
  robot::MotorSet& motors() override { return motors_; }
  robot::Imu& imu() override { return dev_.imu(); }
  std::int64_t device_now_mono_ns(std::int64_t now_mono_ns) const noexcept override {
    return dev_.device_now_mono_ns(now_mono_ns);
  }
  void tick(std::int64_t period_ns, std::int64_t now_mono_ns) noexcept override {
    dev_.tick(period_ns, now_mono_ns);
  }
  std::uint64_t frame_count_violations() const { return motors_.violations; }

 private:
  class CheckedMotors final : public robot::MotorSet {
   public:
    explicit CheckedMotors(sio::FrameLevelSimDevices& dev) : dev_(dev) {}
    void enable() override { dev_.motors().enable(); }
    void disable() noexcept override { dev_.motors().disable(); }
    robot::DeviceStatus cycle(const robot::MotorSetCommand& command, std::int64_t now_mono_ns,
                              robot::MotorSetReading& reading) noexcept override {
      const sio::VirtualBusStats before = dev_.bus().stats();
      const robot::DeviceStatus s = dev_.motors().cycle(command, now_mono_ns, reading);
      const sio::VirtualBusStats& after = dev_.bus().stats();
      for (std::size_t i = 0; i < robot::kMotorCount; ++i) {
        if (after.motors[i].commands_sent - before.motors[i].commands_sent != 1 ||
            after.motors[i].replies_delivered - before.motors[i].replies_delivered > 1) {
          ++violations;
        }
      }
      return s;
    }
    std::uint64_t violations = 0;

   private:
    sio::FrameLevelSimDevices& dev_;
  };

  sio::FrameLevelSimDevices& dev_;
  CheckedMotors motors_;
};

class FrameLevelLoop {
 public:
  FrameLevelLoop(const DeployedConfigs& c, const sio::SimBusConfig& bus)
      : robot_(c.sim),
        dev_(c.io, bus, robot_),
        checked_(dev_),
        loop_(checked_, robot::loop_period_from_seconds(c.control.loop_period_s), c.control) {
    dev_.motors().enable();
  }

  // One loop step; counts cycles that broke "one command, at most one reply per motor" in
  // frame_count_violations(). Returns the motors' status of the step.
  robot::DeviceStatus step(const sc::ReferenceCommand& command) {
    loop_.core().set_reference(command);
    loop_.step(robot_.now_mono_ns(), robot_.now_mono_ns());
    const ss::PlantState t = robot_.truth();
    max_abs_pitch_rad_ = std::max(max_abs_pitch_rad_, std::abs(t.pitch_rad));
    fallen_ = fallen_ || loop_.output().control.fallen;
    ++cycles_;
    return loop_.motors_status();
  }
  void run(double seconds, const sc::ReferenceCommand& command) {
    const auto n = static_cast<int>(std::lround(seconds / period_s()));
    for (int i = 0; i < n; ++i) step(command);
  }

  ss::SimulatedRobot& robot() { return robot_; }
  sio::FrameLevelSimDevices& devices() { return dev_; }
  const robot::MotorSetReading& reading() const { return loop_.core_input().motors; }
  const robot::ImuSample& imu() const { return loop_.core_input().imu; }
  const sc::StateEstimate& estimate() const { return loop_.output().control.estimate; }
  const sc::ControlStatus& status() const { return loop_.output().control; }
  double max_abs_pitch_rad() const { return max_abs_pitch_rad_; }
  bool fallen() const { return fallen_; }
  std::uint64_t cycles() const { return cycles_; }
  std::uint64_t frame_count_violations() const { return checked_.frame_count_violations(); }
  double period_s() const { return loop_.period().dt_s; }

 private:
  ss::SimulatedRobot robot_;
  sio::FrameLevelSimDevices dev_;
  FrameCheckedDevices checked_;
  robot::RobotLoop<robot::ControllerCore> loop_;
  double max_abs_pitch_rad_ = 0.0;
  bool fallen_ = false;
  std::uint64_t cycles_ = 0;
};

}  // namespace satyrr::test
