#pragma once
// Test harness: BalanceController on the lock-step SimulatedRobot with every device
// simulated at the frame level (FrameLevelSimDevices), configured from the deployed
// deploy/config/robot_model.yaml and robot_io.yaml, in the agent's loop order.
#include <algorithm>
#include <cmath>

#include "satyrr/common/config_reader.hpp"
#include "satyrr/robot/control/balance_controller.hpp"
#include "satyrr/robot/control/control_config_yaml.hpp"
#include "satyrr/robot/control/robot_model_yaml.hpp"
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
// (+-95.5 rad): with the classic +-12.5 rad of robot_io.yaml the reported wheel angle
// clamps after 12.5 rad x 0.06 m = 0.75 m of travel (see wheel_range test).
inline DeployedConfigs deployed_configs(bool wide_wheel_range = true) {
  auto root = config::ConfigSection::load_file(SATYRR_ROBOT_MODEL_YAML);
  const sc::RobotModel model = sc::parse_robot_model(root.section("model"));
  DeployedConfigs c{sc::parse_control_config(root.section("control"), model),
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
  c.mode = v_mps == 0.0 ? sc::ReferenceMode::kStop : sc::ReferenceMode::kVelocity;
  c.forward_velocity_mps = v_mps;
  c.valid = true;
  return c;
}

class FrameLevelLoop {
 public:
  FrameLevelLoop(const DeployedConfigs& c, const sio::SimBusConfig& bus)
      : period_s_(c.control.loop_period_s), robot_(c.sim), dev_(c.io, bus, robot_), ctl_(c.control) {
    dev_.motors().enable();
  }

  // One loop step in the agent's order; counts cycles that broke "one command, at most one
  // reply per motor" in frame_count_violations().
  robot::DeviceStatus step(const sc::ReferenceCommand& command) {
    const std::int64_t now = robot_.now_mono_ns();
    const sio::VirtualBusStats before = dev_.bus().stats();
    const robot::DeviceStatus s = dev_.motors().cycle(cmd_, now, reading_);
    const sio::VirtualBusStats& after = dev_.bus().stats();
    for (std::size_t i = 0; i < robot::kMotorCount; ++i) {
      if (after.motors[i].commands_sent - before.motors[i].commands_sent != 1 ||
          after.motors[i].replies_delivered - before.motors[i].replies_delivered > 1) {
        ++frame_count_violations_;
      }
    }
    dev_.imu().poll(now, imu_);
    ctl_.step({reading_, imu_, command, now, period_s_}, out_);
    cmd_ = out_.command;
    dev_.tick(period_s_);
    const ss::PlantState t = robot_.truth();
    max_abs_pitch_rad_ = std::max(max_abs_pitch_rad_, std::abs(t.pitch_rad));
    fallen_ = fallen_ || out_.status.fallen;
    ++cycles_;
    return s;
  }
  void run(double seconds, const sc::ReferenceCommand& command) {
    const auto n = static_cast<int>(std::lround(seconds / period_s_));
    for (int i = 0; i < n; ++i) step(command);
  }

  ss::SimulatedRobot& robot() { return robot_; }
  sio::FrameLevelSimDevices& devices() { return dev_; }
  const robot::MotorSetReading& reading() const { return reading_; }
  const robot::ImuSample& imu() const { return imu_; }
  double max_abs_pitch_rad() const { return max_abs_pitch_rad_; }
  bool fallen() const { return fallen_; }
  std::uint64_t cycles() const { return cycles_; }
  std::uint64_t frame_count_violations() const { return frame_count_violations_; }
  double period_s() const { return period_s_; }

 private:
  double period_s_;
  ss::SimulatedRobot robot_;
  sio::FrameLevelSimDevices dev_;
  sc::BalanceController ctl_;
  robot::MotorSetCommand cmd_{};
  robot::MotorSetReading reading_{};
  robot::ImuSample imu_{};
  sc::ControlOutput out_{};
  double max_abs_pitch_rad_ = 0.0;
  bool fallen_ = false;
  std::uint64_t cycles_ = 0;
  std::uint64_t frame_count_violations_ = 0;
};

}  // namespace satyrr::test
