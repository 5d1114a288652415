#pragma once
// Device interface: what one robot loop step uses of the devices (RobotLoop): the motors and
// the IMU, the clock of their stamps, and the step's end. Backends: RobotDevices (chosen by
// config: real hardware, the plant simulation, or the plant behind CAN frames and VN-100
// packets), and the lock-step simulations themselves (SimulatedRobot, FrameLevelSimDevices).
#include <cstdint>

#include "satyrr/robot/imu.hpp"
#include "satyrr/robot/motor_set.hpp"

namespace satyrr::robot {

class LoopDevices {
 public:
  virtual ~LoopDevices() = default;
  virtual MotorSet& motors() = 0;
  virtual Imu& imu() = 0;
  // Clock of the device stamps for a step at the robot computer's `now_mono_ns`: plant time
  // in lock-step simulation, else `now_mono_ns` itself.
  virtual std::int64_t device_now_mono_ns(std::int64_t now_mono_ns) const noexcept = 0;
  // After each step: advance a simulated plant by one loop period (lock-step) or to
  // `now_mono_ns` (real time); no-op for real hardware. No allocation, lock, log or throw.
  virtual void tick(std::int64_t period_ns, std::int64_t now_mono_ns) noexcept = 0;
};

}  // namespace satyrr::robot
