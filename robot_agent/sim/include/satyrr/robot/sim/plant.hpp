#pragma once
// The plant interface of SATYRR's simulation: what SimulatedRobot, the direct simulated
// devices (sim_devices.hpp), the frame-level devices (robot_sim_io) and the tests drive.
// Two implementations, chosen by config (devices.sim_plant in robot.yaml, SimConfig::backend):
//   AnalyticPlant (analytic_plant.hpp, satyrr::robot_sim): the nonlinear WIP with RK4, the
//     fast default, wheels that never slip;
//   MujocoPlant (satyrr::robot_sim_mujoco, not a pure core): a MuJoCo contact model with
//     tyre-floor friction, so the wheels can slip.
// Shared here: the actuation (the Mini Cheetah impedance law on the command that was set
// actuation_delay_s earlier, |tau| <= peak, torque in the direction of motion derated from the
// knee speed to 0 at the top speed), the body push, time, and the ground-contact counters.
// Conventions (both plants): x forward along the heading, pitch positive when the body leans
// toward +x, yaw counter-clockwise from above, wheel angles relative to the body (zero at x = 0,
// yaw = 0, pitch = 0), hip angle theta_1 (0: leg straight; > 0 folds it).
//
// Hook for other backends (e.g. the frame-level simulated Mini Cheetah): decode a cycle's
// frames into a MotorSetCommand, call set_motor_commands(), answer from joint_states().
#include <Eigen/Dense>
#include <array>
#include <cstdint>

#include "satyrr/robot/control/wip_model.hpp"
#include "satyrr/robot/motor_set.hpp"
#include "satyrr/robot/sim/sim_config.hpp"

namespace satyrr::robot::sim {

// The legs' hard stops (both plants): almost straight, and folded (h = 0.05 m, l = 0.14 m).
inline constexpr double kHipStopMinRad = 0.05;
inline constexpr double kHipStopMaxRad = 1.40;

struct PlantState {
  double x_m = 0.0;        // wheel axle travel along the heading
  double pitch_rad = 0.0;  // forward positive
  double xd_mps = 0.0;
  double pitch_rate_radps = 0.0;
  double yaw_rad = 0.0;
  double yaw_rate_radps = 0.0;
  std::array<double, 2> hip_angle_rad{};  // [left, right] theta_1
  std::array<double, 2> hip_rate_radps{};
  double pos_x_m = 0.0;  // planar position (world frame)
  double pos_y_m = 0.0;
  double height_m = 0.0;  // mean hip-to-wheel distance (output of state(); ignored by reset())
};

// True actuator-side joint state (no quantisation): positions / velocities at the output.
struct JointState {
  double position_rad = 0.0;
  double velocity_radps = 0.0;
  double torque_nm = 0.0;  // torque the motor applied at the last substep (after limits)
};
using JointStates = std::array<JointState, kMotorCount>;

class Plant {
 public:
  virtual ~Plant() = default;
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  // Setup: state (legs default to the nominal height). Time resets to 0.
  virtual void reset(const PlantState& initial) = 0;
  // Impedance commands; take effect actuation_delay_s later. Noexcept, no allocation.
  void set_motor_commands(const MotorSetCommand& command) noexcept;
  // Pure torque commands (kp = kd = 0), convenience for other backends and tests.
  void set_motor_torques(const std::array<double, kMotorCount>& torque_nm) noexcept;
  // Horizontal force on the body CoM until changed (pushes in tests).
  void set_external_body_force(double force_n) noexcept { push_n_ = force_n; }
  // Integrates dt_ns forward (ceil(dt * rate) equal substeps). Noexcept, no allocation.
  virtual void advance(std::int64_t dt_ns) noexcept = 0;

  virtual PlantState state() const noexcept = 0;
  virtual JointStates joint_states() const noexcept = 0;
  // "analytic" or "mujoco".
  virtual const char* backend_name() const noexcept = 0;
  std::int64_t time_ns() const noexcept { return time_ns_; }
  double time_s() const noexcept { return static_cast<double>(time_ns_) * 1e-9; }
  // Ground contact of the body (not the wheels): touching now, contacts begun since reset,
  // the body CoM's speed when the last one began and the largest such speed since reset.
  bool ground_contact() const noexcept { return in_contact_; }
  int ground_impacts() const noexcept { return impacts_; }
  double last_impact_speed_mps() const noexcept { return last_impact_speed_mps_; }
  double peak_impact_speed_mps() const noexcept { return peak_impact_speed_mps_; }
  // Largest |torque| any motor was asked for (before the plant's own limit) since reset.
  double peak_requested_torque_nm() const noexcept { return peak_requested_nm_; }
  // The plant's parameters: the config's model with mass_scale and inertia_scale applied.
  const control::RobotModel& model() const noexcept { return model_; }
  const SimConfig& config() const noexcept { return cfg_; }

 protected:
  // Throws std::invalid_argument when config.validate() does.
  explicit Plant(const SimConfig& config);
  // Clears time, the command queue, the push and the counters (for reset()).
  void reset_common() noexcept;
  // Moves commands that are due at time_ns_ into the applied command.
  void apply_due_commands() noexcept;
  // Torque of motor i for the applied command at joint state (p, v), after the limits;
  // `record`: counts the request in peak_requested_torque_nm().
  double motor_torque_nm(std::size_t i, double position_rad, double velocity_radps,
                         bool record) noexcept;
  // Gearbox and bearing friction torque of a wheel turning at w.
  double wheel_friction_nm(double velocity_radps) const noexcept;
  // Body-ground bookkeeping once per substep: `touching` now, the body CoM speed.
  void note_ground_contact(bool touching, double body_com_speed_mps) noexcept;
  void advance_time_to(std::int64_t t_ns) noexcept { time_ns_ = t_ns; }
  const MotorSetCommand& applied_command() const noexcept { return applied_; }
  double push_force_n() const noexcept { return push_n_; }

  // The torques applied at the last substep (after limits), motor order.
  std::array<double, kMotorCount> applied_torque_nm_{};

 private:
  SimConfig cfg_;
  control::RobotModel model_;
  std::int64_t time_ns_ = 0;
  static constexpr std::size_t kQueue = 128;
  std::array<MotorSetCommand, kQueue> queue_{};
  std::array<std::int64_t, kQueue> queue_due_ns_{};
  std::size_t queue_head_ = 0;  // next write
  std::size_t queue_size_ = 0;
  MotorSetCommand applied_{};
  double peak_requested_nm_ = 0.0;
  double push_n_ = 0.0;
  bool in_contact_ = false;
  int impacts_ = 0;
  double last_impact_speed_mps_ = 0.0;
  double peak_impact_speed_mps_ = 0.0;
};

}  // namespace satyrr::robot::sim
