#include "satyrr/robot_io/sim_mini_cheetah_firmware.hpp"

#include <algorithm>

namespace satyrr::robot_io {

bool SimMiniCheetahFirmware::on_frame(const CanFrame& frame, std::int64_t now_mono_ns,
                                      const JointState& joint, CanFrame& reply) {
  if (frame.id != can_id_) return false;
  ++stats_.frames;
  last_frame_ns_ = now_mono_ns;
  timed_out_ = false;
  SpecialFrame kind{};
  if (is_special(frame, kind)) {
    if (kind == SpecialFrame::kEnterMotorMode) {
      motor_mode_ = true;
      command_ = {};
      ++stats_.enters;
    } else if (kind == SpecialFrame::kExitMotorMode) {
      motor_mode_ = false;
      command_ = {};
      ++stats_.exits;
    } else {
      zero_offset_rad_ = joint.position_rad;
      ++stats_.zeros;
    }
  } else if (motor_mode_ && decode_command(frame, ranges_, command_)) {
    ++stats_.commands;
  }
  MotorReply r;
  r.motor_id = can_id_;
  r.position_rad = joint.position_rad - zero_offset_rad_;
  r.velocity_radps = joint.velocity_radps;
  r.torque_nm = joint.torque_nm;
  reply = encode_reply(master_id_, r, ranges_);
  return true;
}

double SimMiniCheetahFirmware::torque_nm(const JointState& joint, std::int64_t now_mono_ns) {
  if (!motor_mode_) return 0.0;
  if (timeout_ns_ > 0 && now_mono_ns - last_frame_ns_ > timeout_ns_) {
    if (!timed_out_) ++stats_.timeouts;
    timed_out_ = true;
    command_ = {};
  }
  const double p = joint.position_rad - zero_offset_rad_;
  const double tau = command_.kp_nm_per_rad * (command_.position_rad - p) +
                     command_.kd_nm_s_per_rad * (command_.velocity_radps - joint.velocity_radps) +
                     command_.torque_ff_nm;
  return std::clamp(tau, -ranges_.torque_max_nm, ranges_.torque_max_nm);
}

}  // namespace satyrr::robot_io
