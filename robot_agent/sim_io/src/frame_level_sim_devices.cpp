#include "satyrr/robot_sim_io/frame_level_sim_devices.hpp"

#include <stdexcept>
#include <string>

namespace satyrr::robot_sim_io {

namespace {
const SimBusConfig& checked(const SimBusConfig& bus, const robot_io::RobotIoConfig& io) {
  bus.validate();
  if (2.0 * bus.latency_s >= io.motors.reply_deadline_s) {
    throw std::invalid_argument(
        "simulated CAN bus: round trip 2 x latency_s = " + std::to_string(2.0 * bus.latency_s) +
        " s misses motors.reply_deadline_s = " + std::to_string(io.motors.reply_deadline_s) +
        " s on every cycle");
  }
  return bus;
}
}  // namespace

FrameLevelSimDevices::FrameLevelSimDevices(const robot_io::RobotIoConfig& io,
                                           const SimBusConfig& bus,
                                           robot::sim::SimulatedRobot& robot)
    : robot_(robot),
      joints_(robot, io.motors.motors),
      bus_(joints_, joints_, io.motors, checked(bus, io)),
      motors_(bus_, io.motors),
      imu_(robot.imu(), io.imu, bus.imu, bus.seed) {}

void FrameLevelSimDevices::tick(double period_s) noexcept {
  bus_.service(robot_.now_mono_ns());
  robot_.tick(period_s);
}

void FrameLevelSimDevices::tick_ns(std::int64_t period_ns) noexcept {
  bus_.service(robot_.now_mono_ns());
  robot_.tick_ns(period_ns);
}

}  // namespace satyrr::robot_sim_io
