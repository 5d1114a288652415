#include "satyrr/robot_sim_io/plant_joints.hpp"

namespace satyrr::robot_sim_io {

PlantJoints::PlantJoints(
    robot::sim::SimulatedRobot& robot,
    const std::array<robot_io::MotorChannelConfig, robot::kMotorCount>& channels)
    : robot_(robot) {
  for (std::size_t i = 0; i < robot::kMotorCount; ++i) {
    direction_[i] = channels[i].direction;
    offset_rad_[i] = channels[i].offset_rad;
  }
}

void PlantJoints::apply_torques(const std::array<double, robot::kMotorCount>& torque_nm,
                                double dt_s) {
  std::array<double, robot::kMotorCount> joint_nm{};
  for (std::size_t i = 0; i < robot::kMotorCount; ++i) joint_nm[i] = direction_[i] * torque_nm[i];
  robot_.plant().set_motor_torques(joint_nm);
  if (dt_s > 0.0) robot_.tick(dt_s);
}

robot_io::JointStates PlantJoints::read() const {
  const robot::sim::JointStates j = robot_.plant().joint_states();
  robot_io::JointStates out{};
  for (std::size_t i = 0; i < robot::kMotorCount; ++i) {
    out[i].position_rad = direction_[i] * (j[i].position_rad - offset_rad_[i]);
    out[i].velocity_radps = direction_[i] * j[i].velocity_radps;
    out[i].torque_nm = direction_[i] * j[i].torque_nm;
  }
  return out;
}

}  // namespace satyrr::robot_sim_io
