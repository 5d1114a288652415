#pragma once
// The frame-level simulated devices of the robot, for motors.backend: sim_can and
// imu.backend: sim_packets (robot_io.yaml):
//   motors(): the real MiniCheetahMotorSet (same config, same code as on the robot) over a
//             VirtualCanBus whose four simulated Mini Cheetah firmwares drive the plant
//             through PlantJoints;
//   imu():    SimVn100Imu, the robot's SimImu samples as real VN-100 packets through the
//             real parser.
//
//   sim::SimulatedRobot robot(sim_config, origin_mono_ns);
//   FrameLevelSimDevices dev(parse_robot_io_config(io_root),
//                            parse_sim_bus_config(root.section("sim_bus")), robot);
//   dev.motors().enable();
//   loop: now = robot.now_mono_ns();                  // lock-step
//         dev.motors().cycle(cmd, now, reading); dev.imu().poll(now, sample);
//         controller.step(...); cmd = out.command;
//         dev.tick(period_s);                          // = bus.service(now) + robot.tick()
// dev.tick() is robot.tick() plus the firmware's own timeout check between frames; calling
// robot.tick() directly is equivalent while cycle() runs every step.
// As LoopDevices (RobotLoop's devices) it is lock-step like the SimulatedRobot it drives.
// Construction throws std::invalid_argument on an inconsistent config (e.g. a round trip
// 2 x latency_s that misses the reply deadline on every cycle).
#include "satyrr/robot/imu.hpp"
#include "satyrr/robot/loop_devices.hpp"
#include "satyrr/robot/motor_set.hpp"
#include "satyrr/robot/sim/simulated_robot.hpp"
#include "satyrr/robot_io/mini_cheetah_motor_set.hpp"
#include "satyrr/robot_io/robot_io_config.hpp"
#include "satyrr/robot_sim_io/plant_joints.hpp"
#include "satyrr/robot_sim_io/sim_bus_config.hpp"
#include "satyrr/robot_sim_io/sim_vn100_imu.hpp"
#include "satyrr/robot_sim_io/virtual_can_bus.hpp"

namespace satyrr::robot_sim_io {

class FrameLevelSimDevices final : public robot::LoopDevices {
 public:
  // `robot` must outlive this object.
  FrameLevelSimDevices(const robot_io::RobotIoConfig& io, const SimBusConfig& bus,
                       robot::sim::SimulatedRobot& robot);
  FrameLevelSimDevices(const FrameLevelSimDevices&) = delete;
  FrameLevelSimDevices& operator=(const FrameLevelSimDevices&) = delete;

  robot::MotorSet& motors() override { return motors_; }
  robot::Imu& imu() override { return imu_; }
  void tick(double period_s) noexcept;
  void tick_ns(std::int64_t period_ns) noexcept;  // = bus().service(now) + robot.tick_ns()
  std::int64_t device_now_mono_ns(std::int64_t /*now_mono_ns*/) const noexcept override {
    return robot_.now_mono_ns();
  }
  void tick(std::int64_t period_ns, std::int64_t /*now_mono_ns*/) noexcept override {
    tick_ns(period_ns);
  }

  // For tests, fault injection and diagnostics.
  robot_io::MiniCheetahMotorSet& motor_manager() { return motors_; }
  VirtualCanBus& bus() { return bus_; }
  SimVn100Imu& packet_imu() { return imu_; }
  robot::sim::SimulatedRobot& robot() { return robot_; }

 private:
  robot::sim::SimulatedRobot& robot_;
  PlantJoints joints_;
  VirtualCanBus bus_;
  robot_io::MiniCheetahMotorSet motors_;
  SimVn100Imu imu_;
};

}  // namespace satyrr::robot_sim_io
