#pragma once
// The robot's devices, chosen by config (never by #ifdef): real Mini Cheetah motors over
// SocketCAN and a VN-100 over a serial port, or the plant simulation behind the same
// MotorSet / Imu interfaces. With simulated devices the plant advances in tick(): by exactly
// one loop period per step in lock-step (deterministic: a busy machine's scheduling hiccups
// never become physics), or by the measured elapsed time in real-time mode. The simulation
// is reached either directly (sim_plant) or through the real Mini Cheetah motor manager over
// a virtual CAN bus and the real VN-100 parser (sim_can / sim_packets): the frame level.
#include <memory>

#include "robot_config.hpp"
#include "satyrr/robot/imu.hpp"
#include "satyrr/robot/loop_devices.hpp"
#include "satyrr/robot/motor_set.hpp"
#include "satyrr/robot/sim/simulated_robot.hpp"

namespace satyrr::robot_io {
class CanBus;
}
namespace satyrr::robot_sim_io {
class FrameLevelSimDevices;
}

namespace satyrr::robot {

class RobotDevices final : public LoopDevices {
 public:
  // Setup only: opens sockets and ports (throws with the device and errno text).
  explicit RobotDevices(const RobotAgentConfig& cfg, std::int64_t origin_mono_ns);
  ~RobotDevices() override;

  MotorSet& motors() override { return *motors_; }
  Imu& imu() override { return *imu_; }
  // Clock of the device stamps: plant time in lock-step, else the robot computer's clock.
  std::int64_t device_now_mono_ns(std::int64_t now_mono_ns) const noexcept override;
  // After each step: advance the plant (no-op for real hardware). No allocation.
  void tick(std::int64_t period_ns, std::int64_t now_mono_ns) noexcept override;
  // Ground truth of the simulated plant, nullptr on real hardware.
  const sim::SimulatedRobot* simulation() const { return sim_.get(); }
  sim::SimulatedRobot* simulation() { return sim_.get(); }
  const char* description() const { return description_; }

 private:
  std::unique_ptr<sim::SimulatedRobot> sim_;
  std::unique_ptr<robot_sim_io::FrameLevelSimDevices> frames_;  // sim_can / sim_packets
  std::unique_ptr<robot_io::CanBus> bus_;
  std::unique_ptr<MotorSet> motors_;
  std::unique_ptr<Imu> imu_;
  bool lock_step_ = true;
  DevicesConfig inject_;
  std::int64_t origin_mono_ns_ = 0;
  std::int64_t last_tick_mono_ns_ = 0;
  bool silenced_ = false;
  const char* description_ = "";
};

}  // namespace satyrr::robot
