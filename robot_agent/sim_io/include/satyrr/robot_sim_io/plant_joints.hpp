#pragma once
// The simulated robot's four joints as the simulated Mini Cheetah firmware sees them
// (robot_io::JointPhysics), and the simulated clock (SimClock) the virtual bus runs on.
//
// Motor side <-> joint side, per channel, the same mapping MiniCheetahMotorSet applies in
// the other direction (so the two cancel exactly):
//   p_motor = direction (p_joint - offset),  v_motor = direction v_joint,
//   tau_joint = direction tau_motor          (read() reports tau_motor = direction tau_joint)
// apply_torques(): hands the joint torques to Plant::set_motor_torques (they reach the
//   shaft actuation_delay_s later and hold until the next call). dt_s > 0 also advances the
//   robot by SimulatedRobot::tick(dt_s); the virtual bus passes 0 (the loop owns time).
// now_mono_ns() = SimulatedRobot::now_mono_ns().
#include <array>
#include <cstdint>

#include "satyrr/robot/sim/simulated_robot.hpp"
#include "satyrr/robot_io/joint_physics.hpp"
#include "satyrr/robot_io/mini_cheetah_motor_set.hpp"

namespace satyrr::robot_sim_io {

class SimClock {
 public:
  virtual ~SimClock() = default;
  virtual std::int64_t now_mono_ns() const noexcept = 0;
};

class PlantJoints final : public robot_io::JointPhysics, public SimClock {
 public:
  // Direction and offset per motor from `channels` (robot::Motor order).
  PlantJoints(robot::sim::SimulatedRobot& robot,
              const std::array<robot_io::MotorChannelConfig, robot::kMotorCount>& channels);

  void apply_torques(const std::array<double, robot::kMotorCount>& torque_nm, double dt_s) override;
  robot_io::JointStates read() const override;
  std::int64_t now_mono_ns() const noexcept override { return robot_.now_mono_ns(); }

 private:
  robot::sim::SimulatedRobot& robot_;
  std::array<double, robot::kMotorCount> direction_{};
  std::array<double, robot::kMotorCount> offset_rad_{};
};

}  // namespace satyrr::robot_sim_io
