#pragma once
// Filtered tilt command and its first and second time derivatives, at the HMI rate.
//
// A critically damped second-order tracking filter with natural frequency w = 2*pi*f_c:
//   y'' = w^2 (u - y) - 2 w y'
// integrated with semi-implicit Euler at the step dt (stable for w*dt < 1; the config
// limits f_c so that w*dt <= 0.5 at 1 kHz). Outputs y (the tilt sent), y' and y'' which are
// consistent with it, so the robot's integration of accEqn sees a smooth signal.
// DC gain 1, -40 dB/decade above f_c for y. reset() returns to rest at a given value.
namespace satyrr::hmi {

struct TiltDerivatives {
  double tilt_rad = 0.0;
  double rate_radps = 0.0;
  double accel_radps2 = 0.0;
};

class TiltDerivativeFilter {
 public:
  explicit TiltDerivativeFilter(double cutoff_hz);
  void reset(double value_rad = 0.0) noexcept;
  TiltDerivatives step(double input_rad, double dt_s) noexcept;
  double cutoff_hz() const noexcept { return cutoff_hz_; }

 private:
  double cutoff_hz_;
  double w_;
  double y_ = 0.0;
  double yd_ = 0.0;
};

}  // namespace satyrr::hmi
