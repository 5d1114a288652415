#pragma once
// MujocoPlant: the Plant (satyrr/robot/sim/plant.hpp) on MuJoCo 2.2: the robot of mjcf.hpp
// on a floor, with contacts, so the tyres can slip (sliding friction sim.mujoco.tyre_friction)
// and the body lands on its knees or torso box when it falls. Same interface, conventions and
// actuation as the AnalyticPlant (the Mini Cheetah law from plant.hpp at every MuJoCo step on
// the command of actuation_delay_s earlier, the same wheel and hip friction); so the direct
// and frame-level simulated devices drive it unchanged.
//
// Per MuJoCo step (mj_step1, forces, mj_step2; Euler): hip torques on the hip joints; a wheel
// torque on its wheel and (wheel_torque_reacts_on_body) its reaction on the torso about the
// axle (the wheel motors sit in the body), the push on the torso's CoM along the heading.
// advance(dt) takes ceil(dt / sim.mujoco.timestep_s) equal steps. No allocation after
// construction (mj_step uses mjData's own stack); runs are deterministic (no threads, no
// randomness: the same inputs give bit-identical runs).
//
// State (PlantState as the analytic plant's): pitch and yaw are the torso's ZYX Euler angles
// (yaw unwrapped), their rates the Euler rates; x_m integrates the axle midpoint's speed
// along the heading (the truth: the wheels' own turning says where odometry thinks it is);
// pos_* the axle midpoint; hip angles from the hip joints; wheel angles relative to the body.
// Not modelled: the belt's compliance beyond MuJoCo's soft equality, the tyre's width
// (a sphere: one contact point) and rolling resistance; cones come later (contype 2 geoms).
#include <array>
#include <cstdint>
#include <memory>

#include "satyrr/robot/sim/plant.hpp"

struct mjModel_;
struct mjData_;

namespace satyrr::robot::sim_mujoco {

class MujocoPlant final : public sim::Plant {
 public:
  // Throws std::invalid_argument when config.validate() does or MuJoCo refuses the model.
  explicit MujocoPlant(const sim::SimConfig& config);
  ~MujocoPlant() override;

  void reset(const sim::PlantState& initial) override;
  void advance(std::int64_t dt_ns) noexcept override;
  sim::PlantState state() const noexcept override;
  sim::JointStates joint_states() const noexcept override;
  const char* backend_name() const noexcept override { return "mujoco"; }

  // Diagnostics: MuJoCo steps since reset, and the simulator's warnings (bad accelerations,
  // solver trouble; 0 in a healthy run).
  std::int64_t steps() const noexcept { return steps_; }
  int mujoco_warnings() const noexcept;
  // Slip of each tyre at its contact (m/s along the heading; left, right): the contact point's
  // speed over the floor; 0 when it rolls, and when the tyre is off the floor.
  std::array<double, 2> tyre_slip_mps() const noexcept;
  // Normal force of each tyre on the floor (N; left, right).
  std::array<double, 2> tyre_normal_force_n() const noexcept;

 private:
  struct Ids;
  void step_once(double h_s) noexcept;
  double hip_angle_rad(int leg) const noexcept;
  bool body_touches_floor() const noexcept;
  double axle_speed_mps() const noexcept;  // along the heading

  mjModel_* model_ = nullptr;
  mjData_* data_ = nullptr;
  std::unique_ptr<Ids> ids_;
  double x_m_ = 0.0;
  double yaw_offset_rad_ = 0.0;  // multiples of 2 pi: yaw unwrapped
  double last_raw_yaw_rad_ = 0.0;
  std::int64_t steps_ = 0;
};

}  // namespace satyrr::robot::sim_mujoco
