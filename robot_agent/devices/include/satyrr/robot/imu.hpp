#pragma once
// Device interface: the torso IMU (VN-100 in the lab). The IMU runs slower than the loop
// (200 Hz vs 833 Hz): poll() returns the newest sample and its own stamp, so the estimator
// knows the sample's age.
#include <cstdint>

#include "satyrr/robot/motor_set.hpp"

namespace satyrr::robot {

struct ImuSample {
  // Pitch is positive when the body leans toward +x (forward), the convention of the
  // paper's K and accEqn.
  double pitch_rad = 0.0;
  double pitch_rate_radps = 0.0;
  double roll_rad = 0.0;
  double yaw_rate_radps = 0.0;
  std::int64_t sample_stamp_mono_ns = 0;  // when the IMU measured it
  std::uint64_t sample_count = 0;         // increments with every new sample
  bool valid = false;
};

class Imu {
 public:
  virtual ~Imu() = default;
  // Non-blocking: updates `latest` if a new sample arrived. No allocation, lock or throw.
  virtual DeviceStatus poll(std::int64_t now_mono_ns, ImuSample& latest) noexcept = 0;
};

}  // namespace satyrr::robot
