#include "satyrr/robot/core/robot_core.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace satyrr::robot::core {
namespace {

constexpr std::uint32_t kMotorSilentBits = kMotorFaultNoReply;

}  // namespace

// The IMU sample's age the supervisor judges: the controller's (its previous step). Before the
// controller has had a sample, this step's sample, the age the controller computes from it in
// this step (the first step of a robot whose IMU already streams is not stale); no sample at
// all yet counts as stale (SAFETY.md: FAULTED, "IMU stale", until fault_clear_hold_s after the
// first sample; issue 27 item 6; it used to be age 0, i.e. fresh).
double RobotCore::imu_age_s(const RobotStepInput& in) const noexcept {
  if (last_status_.estimate.valid) return last_status_.estimate.imu_age_s;
  if (!in.imu.valid) return std::numeric_limits<double>::infinity();
  return std::max(0.0,
                  static_cast<double>(in.device_now_mono_ns - in.imu.sample_stamp_mono_ns) * 1e-9);
}

RobotCore::RobotCore(const control::ControlConfig& control, const safety::SafetyConfig& safety,
                     safety::EstopLatch restored_latch, bool latch_store_corrupt)
    : RobotCore(control, safety, safety::supervisor_start(restored_latch, latch_store_corrupt)) {}

RobotCore::RobotCore(const control::ControlConfig& control, const safety::SafetyConfig& safety,
                     const safety::SupervisorStart& start)
    : controller_(control),
      supervisor_(safety, start),
      // A fallen robot that has been stood up again (well inside the fall limit) gets a
      // fresh controller; the supervisor still requires IDLE -> BALANCING -> arm.
      upright_reset_pitch_rad_(0.25 * control.fall.pitch_limit_rad) {}

void RobotCore::step(const RobotStepInput& in, RobotStepOutput& out) noexcept {
  // 1. Safety, from this step's inputs and the controller's previous status.
  safety::SafetyInput s;
  s.now_mono_ns = in.now_mono_ns;
  s.command.present = in.command_present;
  if (in.command_present) {
    const CommandSample& c = in.command;
    s.command.age_s = static_cast<double>(in.now_mono_ns - c.receive_mono_ns) * 1e-9;
    s.command.session_id = c.session_id;
    s.command.seq = c.seq;
    s.command.writer = c.writer;
    s.command.setpoint = c.setpoint;
  }
  s.link = in.link;
  s.estop = in.estop;
  s.peers = in.peers;
  s.op = in.op;
  s.store = in.store;
  for (std::size_t i = 0; i < kMotorCount; ++i) {
    if (in.motors.motor_faults[i] & kMotorSilentBits) s.devices.motor_silent_mask |= 1U << i;
  }
  s.devices.can_bus_off = (in.motors.bus_faults & kBusFaultBusOff) != 0;
  s.devices.imu_age_s = imu_age_s(in);
  // A limit clipped only what reached the motors: while they were damped (IDLE waiting for
  // the operator's enable, ESTOPPED) the controller's command was discarded, and its
  // saturation says nothing about lost authority.
  s.devices.torque_saturated =
      last_balancing_ && (last_status_.wheel_torque_saturated || last_status_.hip_torque_saturated);
  s.devices.speed_saturated = last_balancing_ && last_status_.speed_limited;
  s.controller.ready = last_status_.estimate.valid && !last_status_.fallen;
  s.controller.fallen = last_status_.fallen;
  s.controller.measured_forward_speed_mps = last_status_.estimate.xd_mps;
  s.controller.reference_forward_speed_mps = last_status_.reference.xd_mps;
  s.controller.reference_forward_accel_mps2 = last_status_.reference.xdd_mps2;
  s.controller.height_settled = last_status_.height_settled && last_lowered_;
  supervisor_.step(s, out.safety);
  const safety::SafetyOutput& so = out.safety;

  // 2. The reference the controller may follow: the operator's set-point when the supervisor
  //    lets it drive, else a controlled stop with the state's stop profile (deceleration and
  //    jerk); the same profile brings the speed down to a lowered cap.
  control::ReferenceCommand ref;
  ref.valid = true;
  if (so.commands_drive && in.command_present) ref.setpoint = in.command.setpoint;
  ref.speed_cap_mps = so.speed_cap_mps;
  ref.stop = so.ramp_to_zero;
  ref.profile = {so.ramp_decel_mps2, so.ramp_jerk_mps3};
  // Settle then cut: down to the controller's minimum height before the motors are damped.
  if (so.lower_body) ref.height_m = controller_.config().height.min_height_m;
  last_lowered_ = so.lower_body;

  // 3. Balance.
  control::ControlInput ci;
  ci.motors = in.motors;
  ci.imu = in.imu;
  ci.command = ref;
  ci.now_mono_ns = in.device_now_mono_ns;
  ci.dt_s = in.dt_s;
  control::ControlOutput co;
  controller_.step(ci, co);
  out.control = co.status;
  out.motors = co.command;
  out.controller_reset = false;

  // 4. The supervisor's motor mode has the last word: damped, never limp.
  if (so.motor_mode == safety::MotorMode::kDamped) {
    for (auto& m : out.motors.motors) {
      m = MotorCommand{};
      m.kd_nm_s_per_rad = controller_.config().fall.damping_kd_nm_s_per_rad;
    }
    out.control.wheel_torque_nm = {0.0, 0.0};
    out.control.hip_torque_nm = {0.0, 0.0};
    if (so.state == safety::SafetyState::kIdle && co.status.fallen && co.status.estimate.valid &&
        std::abs(co.status.estimate.pitch_rad) < upright_reset_pitch_rad_) {
      controller_.reset();
      out.controller_reset = true;
    }
  }
  last_status_ = out.control;
  last_balancing_ = so.motor_mode == safety::MotorMode::kBalancing;
}

}  // namespace satyrr::robot::core
