#pragma once
// The robot's plain copy of a TeleopCommand as it arrived, handed from the DDS listener to
// the loop through a LatestSlot (trivially copyable, no DDS types in the loop).
#include <cstdint>

namespace satyrr::robot {

enum class CommandMode : std::uint8_t { kStop = 0, kVelocity = 1, kAcceleration = 2 };

struct CommandSample {
  std::uint64_t session_id = 0;
  std::uint32_t seq = 0;
  std::int64_t sample_stamp_realtime_ns = 0;
  std::int64_t send_stamp_realtime_ns = 0;
  std::int64_t receive_stamp_realtime_ns = 0;  // DDS reception stamp (robot clock)
  std::int64_t receive_mono_ns = 0;
  CommandMode mode = CommandMode::kStop;
  double forward_velocity_mps = 0.0;
  double yaw_rate_radps = 0.0;
  double tilt_des_rad = 0.0;
  double tilt_des_rate_radps = 0.0;
  double tilt_des_accel_radps2 = 0.0;
  bool arm_request = false;
};

}  // namespace satyrr::robot
