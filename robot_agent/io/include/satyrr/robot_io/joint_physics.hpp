#pragma once
// What the simulated motors drive: four joints (robot::Motor order) that take torques and
// report their state. The plant simulation (robot_agent/sim) adapts to this interface;
// IndependentJoints is a simple built-in one for tests and satyrr_sim_motors:
//   J dv/dt = tau - b v,  dp/dt = v  (semi-implicit Euler, per joint)
#include <array>

#include "satyrr/robot/motor_set.hpp"

namespace satyrr::robot_io {

struct JointState {
  double position_rad = 0.0;
  double velocity_radps = 0.0;
  double torque_nm = 0.0;  // torque last applied
};
using JointStates = std::array<JointState, robot::kMotorCount>;

class JointPhysics {
 public:
  virtual ~JointPhysics() = default;
  // Applies the torques for dt_s and advances the joints.
  virtual void apply_torques(const std::array<double, robot::kMotorCount>& torque_nm,
                             double dt_s) = 0;
  virtual JointStates read() const = 0;
};

class IndependentJoints final : public JointPhysics {
 public:
  explicit IndependentJoints(double inertia_kg_m2 = 0.01, double damping_nm_s = 0.05)
      : inertia_(inertia_kg_m2), damping_(damping_nm_s) {}
  void apply_torques(const std::array<double, robot::kMotorCount>& torque_nm,
                     double dt_s) override {
    for (std::size_t i = 0; i < state_.size(); ++i) {
      auto& s = state_[i];
      s.torque_nm = torque_nm[i];
      s.velocity_radps += dt_s * (torque_nm[i] - damping_ * s.velocity_radps) / inertia_;
      s.position_rad += dt_s * s.velocity_radps;
    }
  }
  JointStates read() const override { return state_; }
  void set(std::size_t i, const JointState& s) { state_[i] = s; }

 private:
  double inertia_;
  double damping_;
  JointStates state_{};
};

}  // namespace satyrr::robot_io
