#pragma once
// The HMI step, called by hmi_agent at 1 kHz: raw sensor values in, command and actuator
// forces out. Pure: stamps and dt come in as arguments; no allocation, lock, log or throw.
//
//   raw load cells --ForcePlate--> wrench, CoP, occupancy
//   actuator lengths --TorsoKinematics--> q = (p_x, gamma_h), J;  qdot by filtered difference
//   source (torso | CoP | joystick) --> p_x_in, gamma_in;  theta_H = atan2(p_x_in, h_pivot)
//   velocity mode: xdot = V(p_x_in), yaw = Y(gamma_in)
//   acceleration mode: theta_R = T(theta_H) -> TiltDerivativeFilter -> (tilt, rate, accel), yaw =
//   Y(gamma_in) force feedback --gate (fresh, operator on, driven, velocity mapping), ramp, slew-->
//     --HMI port of the passivity network (effort: feedback force, flow: velocity command)-->
//   spring + force feedback --J^-T, saturate, ramp--> actuator forces
// Stop (mode kStop, all set-points 0, the tilt filter reset) when: nobody on the plate (plate
// or torso source), the HMI device sample is invalid or older than max_sample_age, the
// torso kinematics fail (torso source), or the joystick is disconnected (joystick source).
// A device fault or actuators_enable = false ramps the actuator forces out; a lost robot
// link does not (the pipeline never sees it).
#include <array>
#include <cstdint>
#include <memory>

#include "satyrr/common/teleop_setpoint.hpp"
#include "satyrr/hmi/hmi_config.hpp"
#include "satyrr/hmi/tilt_derivative_filter.hpp"

namespace satyrr::hmi {

struct HmiRawSample {
  CellArray load_cell_v{};                    // raw load-cell values (calibration in config)
  std::array<double, 2> actuator_length_m{};  // left, right
  std::int64_t sample_stamp_mono_ns = 0;      // when it was measured, HMI host clock
  std::int64_t sample_stamp_realtime_ns = 0;
  bool valid = false;
};

struct JoystickState {
  bool connected = false;
  double forward = 0.0;  // -1..1, +1 = full forward lean
  double twist = 0.0;    // -1..1, +1 = full left twist
};

struct HmiStepInput {
  HmiRawSample raw;
  JoystickState joystick;
  ForceFeedbackInput force_feedback;
  FeedbackConditions feedback;       // operator enable, robot driven (HmiLoop)
  passivity::RemotePort robot_port;  // the robot's newest PassivityPort
  bool actuators_enable = true;
  std::int64_t now_mono_ns = 0;
};

// Why no motion is commanded. Values equal idl/HmiState.idl's HmiStopReason (static_asserts
// at the HMI's DDS edge); kLinkDown comes from HmiLoop, never from the pipeline.
enum class StopReason : std::uint8_t {
  kNone = 0,
  kNobodyOnPlate = 1,
  kDeviceFault = 2,
  kKinematicsFault = 3,
  kJoystickDisconnected = 4,
  kLinkDown = 5,
};

struct HmiStepOutput {
  // The operator's set-point (arm_request is HmiLoop's: always false here).
  TeleopSetpoint setpoint;
  InputSource source = InputSource::kTorso;
  std::int64_t sample_stamp_realtime_ns = 0;
  StopReason stop_reason = StopReason::kNone;
  bool nobody_on_plate = true;
  bool device_fault = false;
  // HMI state.
  Wrench wrench;
  double cop_x_m = 0.0, cop_y_m = 0.0;
  bool cop_valid = false;
  double torso_px_m = 0.0, torso_gamma_rad = 0.0;
  double p_x_input_m = 0.0, gamma_input_rad = 0.0, theta_h_rad = 0.0;
  double sensitivity_mps_per_rad = 0.0;
  // Actuator force commands to write (N, left/right), |f| <= max_force_n.
  std::array<double, 2> actuator_force_n{};
  double spring_ramp = 0.0, feedback_ramp = 0.0;
  // Force feedback (FORCE_FEEDBACK.md): gain x the received estimate (fresh samples only),
  // the force rendered after ramps, rate limit and the passivity controller (generalised
  // force on p_x, N), the controller's scale this step and the HMI port's energies.
  double feedback_scaled_n = 0.0;
  double feedback_force_n = 0.0;
  double passivity_scale = 1.0;
  passivity::PortEnergies port;
  double port_flow_mps = 0.0;  // the port's flow: the velocity command
  std::int64_t feedback_sample_stamp_realtime_ns =
      0;  // the ForceFeedback sample rendered (0: none)
};

class HmiPipeline {
 public:
  explicit HmiPipeline(const HmiConfig& config);  // throws on inconsistent geometry
  void step(const HmiStepInput& in, double dt_s, HmiStepOutput& out) noexcept;

  const HmiConfig& config() const noexcept { return config_; }
  const ForcePlate& force_plate() const noexcept { return plate_; }
  const TorsoKinematics& kinematics() const noexcept { return kinematics_; }

 private:
  HmiConfig config_;
  ForcePlate plate_;
  TorsoKinematics kinematics_;
  TorsoForceRenderer forces_;
  std::unique_ptr<ForceFeedbackRenderer> ff_renderer_;
  ForceFeedbackGate ff_gate_;
  passivity::PassivityPort port_;
  TiltDerivativeFilter tilt_filter_;
  Eigen::Vector2d q_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d q_prev_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d qdot_ = Eigen::Vector2d::Zero();
  bool have_q_ = false;
};

}  // namespace satyrr::hmi
