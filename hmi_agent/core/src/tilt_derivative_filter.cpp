#include "satyrr/hmi/tilt_derivative_filter.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace satyrr::hmi {

TiltDerivativeFilter::TiltDerivativeFilter(double cutoff_hz)
    : cutoff_hz_(cutoff_hz), w_(2.0 * std::numbers::pi * cutoff_hz) {
  if (!(cutoff_hz > 0.0) || !std::isfinite(cutoff_hz))
    throw std::invalid_argument("TiltDerivativeFilter: cutoff must be > 0");
}

void TiltDerivativeFilter::reset(double value_rad) noexcept {
  y_ = value_rad;
  yd_ = 0.0;
}

TiltDerivatives TiltDerivativeFilter::step(double input_rad, double dt_s) noexcept {
  if (!(dt_s > 0.0) || !std::isfinite(input_rad)) return {y_, yd_, 0.0};
  const double ydd = w_ * w_ * (input_rad - y_) - 2.0 * w_ * yd_;
  yd_ += ydd * dt_s;
  y_ += yd_ * dt_s;
  // The acceleration that was integrated this step (re-evaluating it with the updated y
  // and the same input would add a spurious w^2 * y' * dt).
  return {y_, yd_, ydd};
}

}  // namespace satyrr::hmi
