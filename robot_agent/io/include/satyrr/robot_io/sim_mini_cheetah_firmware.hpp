#pragma once
// The motor-side half of the Mini Cheetah protocol, as the bgkatz firmware behaves:
// answers every frame addressed to its id with a reply (position, velocity, torque);
// FC enters motor mode, FD leaves it (rest mode, zero torque), FE makes the current
// position zero; a command frame is only obeyed in motor mode. Its own CAN timeout: when
// no frame arrived for timeout_s, the command is zeroed (kp = kd = t = 0: the joint goes
// limp). Torque law: tau = clamp(kp (p_des - p) + kd (v_des - v) + t_ff, +-torque_max).
// Pure: time comes in as arguments.
#include <cstdint>

#include "satyrr/robot_io/joint_physics.hpp"
#include "satyrr/robot_io/mini_cheetah_codec.hpp"

namespace satyrr::robot_io {

struct SimFirmwareStats {
  std::uint64_t frames = 0;
  std::uint64_t commands = 0;
  std::uint64_t enters = 0;
  std::uint64_t exits = 0;
  std::uint64_t zeros = 0;
  std::uint64_t timeouts = 0;
};

class SimMiniCheetahFirmware {
 public:
  SimMiniCheetahFirmware(std::uint8_t can_id, std::uint32_t master_id, const MotorRanges& ranges,
                         double timeout_s)
      : can_id_(can_id),
        master_id_(master_id),
        ranges_(ranges),
        timeout_ns_(static_cast<std::int64_t>(timeout_s * 1e9)) {}

  // Handles a frame seen on the bus; true, with `reply` filled, when it was for this motor.
  bool on_frame(const CanFrame& frame, std::int64_t now_mono_ns, const JointState& joint,
                CanFrame& reply);
  // Torque to apply now (also applies the firmware timeout).
  double torque_nm(const JointState& joint, std::int64_t now_mono_ns);

  bool motor_mode() const { return motor_mode_; }
  bool timed_out() const { return timed_out_; }
  std::uint8_t can_id() const { return can_id_; }
  const robot::MotorCommand& command() const { return command_; }
  const SimFirmwareStats& stats() const { return stats_; }
  double zero_offset_rad() const { return zero_offset_rad_; }

 private:
  std::uint8_t can_id_;
  std::uint32_t master_id_;
  MotorRanges ranges_;
  std::int64_t timeout_ns_;
  bool motor_mode_ = false;
  bool timed_out_ = false;
  std::int64_t last_frame_ns_ = 0;
  double zero_offset_rad_ = 0.0;  // firmware position = joint position - offset
  robot::MotorCommand command_{};
  SimFirmwareStats stats_;
};

}  // namespace satyrr::robot_io
