#include "satyrr/hmi/hmi_pipeline.hpp"

#include <cmath>
#include <numbers>

namespace satyrr::hmi {
namespace {
// Setup: a config built in code is checked like a parsed one before any part is built.
const HmiConfig& validated(const HmiConfig& c) {
  c.validate();
  return c;
}
}  // namespace

HmiPipeline::HmiPipeline(const HmiConfig& config)
    : config_(validated(config)),
      plate_(config.plate),
      kinematics_(config.torso),
      forces_(config.pilot.spring, config.actuators),
      ff_renderer_(make_force_feedback_renderer(config.force_feedback)),
      ff_gate_(config.force_feedback),
      port_({passivity::PortSign::kHmi, config.force_feedback.passivity_control,
             config.force_feedback.passivity_tolerance_j}),
      tilt_filter_(config.pilot.tilt_derivative_cutoff_hz) {}

void HmiPipeline::step(const HmiStepInput& in, double dt_s, HmiStepOutput& out) noexcept {
  const auto& pilot = config_.pilot;
  out = HmiStepOutput{};
  out.source = pilot.source;
  out.sensitivity_mps_per_rad = pilot.sensitivity_mps_per_rad();
  out.sample_stamp_realtime_ns = in.raw.sample_stamp_realtime_ns;

  const double age_s = static_cast<double>(in.now_mono_ns - in.raw.sample_stamp_mono_ns) * 1e-9;
  out.device_fault =
      !in.raw.valid || age_s > config_.max_sample_age_s || age_s < -config_.max_sample_age_s;

  // Force plate.
  if (!out.device_fault) {
    const ForcePlateReading plate = plate_.update(in.raw.load_cell_v);
    out.wrench = plate.wrench;
    out.cop_x_m = plate.cop_x_m;
    out.cop_y_m = plate.cop_y_m;
    out.cop_valid = plate.cop_valid;
    out.nobody_on_plate = !plate.occupied;
  }

  // Torso kinematics and velocity.
  bool kinematics_ok = false;
  Eigen::Matrix2d jac = kinematics_.jacobian(q_);
  if (!out.device_fault) {
    const Eigen::Vector2d l(in.raw.actuator_length_m[0], in.raw.actuator_length_m[1]);
    kinematics_ok = kinematics_.solve(l, q_);
    if (kinematics_ok) {
      jac = kinematics_.jacobian(q_);
      if (have_q_ && dt_s > 0.0) {
        const double tau = 1.0 / (2.0 * std::numbers::pi * pilot.spring.velocity_filter_cutoff_hz);
        const double a = dt_s / (dt_s + tau);
        qdot_ += a * ((q_ - q_prev_) / dt_s - qdot_);
      }
      q_prev_ = q_;
      have_q_ = true;
    }
  }
  out.torso_px_m = q_(0);
  out.torso_gamma_rad = q_(1);

  // Input selection.
  bool input_ok = true;
  switch (pilot.source) {
    case InputSource::kTorso:
      out.p_x_input_m = q_(0);
      out.gamma_input_rad = q_(1);
      if (out.device_fault)
        out.stop_reason = StopReason::kDeviceFault;
      else if (!kinematics_ok)
        out.stop_reason = StopReason::kKinematicsFault;
      else if (out.nobody_on_plate)
        out.stop_reason = StopReason::kNobodyOnPlate;
      break;
    case InputSource::kForcePlate:
      out.p_x_input_m = out.cop_x_m - config_.plate.home_cop_x_m;
      out.gamma_input_rad = kinematics_ok ? q_(1) : 0.0;
      if (out.device_fault)
        out.stop_reason = StopReason::kDeviceFault;
      else if (out.nobody_on_plate)
        out.stop_reason = StopReason::kNobodyOnPlate;
      break;
    case InputSource::kJoystick:
      out.p_x_input_m = in.joystick.forward * pilot.velocity.input_max;
      out.gamma_input_rad = in.joystick.twist * pilot.yaw.input_max;
      if (!in.joystick.connected) out.stop_reason = StopReason::kJoystickDisconnected;
      break;
  }
  input_ok = out.stop_reason == StopReason::kNone;
  out.theta_h_rad = std::atan2(out.p_x_input_m, pilot.pivot_height_m);
  if (pilot.source == InputSource::kJoystick)
    out.theta_h_rad = in.joystick.forward * pilot.tilt.input_max;

  // Mapping.
  TeleopSetpoint& sp = out.setpoint;
  if (!input_ok) {
    sp.mode = TeleopMode::kStop;
    tilt_filter_.reset(0.0);
  } else if (pilot.mapping == MappingMode::kVelocity) {
    sp.mode = TeleopMode::kVelocity;
    sp.forward_velocity_mps = pilot.velocity(out.p_x_input_m);
    sp.yaw_rate_radps = pilot.yaw(out.gamma_input_rad);
  } else {
    sp.mode = TeleopMode::kAcceleration;
    const TiltDerivatives d = tilt_filter_.step(pilot.tilt(out.theta_h_rad), dt_s);
    sp.tilt_des_rad = d.tilt_rad;
    sp.tilt_des_rate_radps = d.rate_radps;
    sp.tilt_des_accel_radps2 = d.accel_radps2;
    sp.yaw_rate_radps = pilot.yaw(out.gamma_input_rad);
  }

  // Actuator forces: the spring stays on while the HMI's own devices are healthy, whatever
  // the robot link does; the feedback hook is gated by its own freshness.
  Eigen::Vector2d tau_ff =
      ff_gate_.step(*ff_renderer_, in.force_feedback, q_, in.feedback, in.now_mono_ns, dt_s);
  // The HMI port of the passivity network: effort = the feedback force on p_x, flow = the
  // velocity the operator commands: the velocity command in the velocity mapping, the robot's
  // reported velocity in the acceleration mapping (there the robot integrates the command), 0
  // while stopped (FORCE_FEEDBACK.md).
  if (in.robot_port.present) port_.on_remote(in.robot_port.session_id, in.robot_port.energy_in_j);
  const double flow = sp.mode == TeleopMode::kVelocity       ? sp.forward_velocity_mps
                      : sp.mode == TeleopMode::kAcceleration ? in.feedback.robot_velocity_mps
                                                             : 0.0;
  const passivity::PortStep ps = port_.step(tau_ff(0), flow, true, dt_s);
  tau_ff(0) = ps.output;
  out.feedback_scaled_n = ff_gate_.scaled()(0);
  out.feedback_force_n = tau_ff(0);
  out.passivity_scale = ps.scale;
  out.port = port_.energies();
  out.port_flow_mps = flow;
  out.feedback_sample_stamp_realtime_ns =
      in.force_feedback.present ? in.force_feedback.sample_stamp_realtime_ns : 0;
  const bool healthy = !out.device_fault && kinematics_ok;
  const TorsoForces f = forces_.step(q_, qdot_, jac, tau_ff, in.actuators_enable && healthy, dt_s);
  out.actuator_force_n = {f.actuator_force_n(0), f.actuator_force_n(1)};
  out.spring_ramp = f.ramp;
  out.feedback_ramp = ff_gate_.ramp();
}

}  // namespace satyrr::hmi
