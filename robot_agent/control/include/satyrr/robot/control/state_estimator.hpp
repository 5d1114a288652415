#pragma once
// State estimate from what the hardware gives (paper §IV).
//
// Inputs: wheel encoder angles psi_L, psi_R relative to the body (positive = rolling
// forward), wheel motor velocities, hip angles theta_1 (see robot_model.hpp), and the IMU's
// pitch / pitch rate with their own sample stamp (VN-100 at 200 Hz, slower than the loop).
//   age      = now - imu.sample_stamp            (s, the estimate knows it)
//   theta    = imu.pitch + imu.pitch_rate * min(age, imu_max_age)   (if extrapolate_pitch)
//   thetad   = imu.pitch_rate
//   psi      = (psi_L + psi_R) / 2                (left/right averaged as in the paper)
//   x_w      = r (psi + theta) - x_0              (absolute wheel angle = relative + pitch)
//   xd_w     = r (psid + thetad)
//   gamma    = r / r_c (psi_R - psi_L) - gamma_0  (paper; pitch cancels)
//   h        = mean over legs of 2 l cos theta_1
// x_0 and gamma_0 are latched at the first valid update after reset(): the robot starts at
// x = 0, gamma = 0. update() is allocation-free and noexcept.
#include <cstdint>

#include "satyrr/robot/control/control_config.hpp"
#include "satyrr/robot/imu.hpp"
#include "satyrr/robot/motor_set.hpp"

namespace satyrr::robot::control {

struct StateEstimate {
  double x_m = 0.0;
  double xd_mps = 0.0;
  double pitch_rad = 0.0;
  double pitch_rate_radps = 0.0;
  double yaw_rad = 0.0;
  double yaw_rate_radps = 0.0;
  double height_m = 0.0;  // mean hip-to-wheel distance
  double height_rate_mps = 0.0;
  double hip_angle_rad[2] = {0.0, 0.0};  // [left, right]
  double hip_rate_radps[2] = {0.0, 0.0};
  double imu_age_s = 0.0;
  bool imu_stale = true;  // no sample yet, invalid, or older than imu_max_age
  bool valid = false;     // an IMU sample has been seen since reset()
};

class StateEstimator {
 public:
  explicit StateEstimator(const ControlConfig& config);
  void reset() noexcept;  // re-latch the x / yaw origin at the next valid update
  const StateEstimate& update(const MotorSetReading& motors, const ImuSample& imu,
                              std::int64_t now_mono_ns) noexcept;
  const StateEstimate& estimate() const { return est_; }

 private:
  RobotModel model_;
  EstimatorConfig cfg_;
  StateEstimate est_;
  bool origin_set_ = false;
  double x0_m_ = 0.0;
  double yaw0_rad_ = 0.0;
};

}  // namespace satyrr::robot::control
