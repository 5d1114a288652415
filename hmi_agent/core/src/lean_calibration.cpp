#include "satyrr/hmi/lean_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace satyrr::hmi {
namespace {
constexpr double kMinLeanRad = 0.02;
constexpr std::size_t kMinSamples = 100;

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const auto idx = static_cast<std::size_t>(std::floor(q * static_cast<double>(v.size() - 1)));
  return v[idx];
}
}  // namespace

LeanCalibration compute_lean_calibration(std::span<const double> theta_h_rad, double percentile) {
  if (!(percentile > 0.5 && percentile <= 1.0))
    throw std::invalid_argument("calibration percentile must be in (0.5, 1]");
  std::vector<double> fwd, back;
  for (double t : theta_h_rad) {
    if (!std::isfinite(t)) continue;
    if (t >= kMinLeanRad) fwd.push_back(t);
    if (t <= -kMinLeanRad) back.push_back(-t);
  }
  if (fwd.size() < kMinSamples || back.size() < kMinSamples)
    throw std::invalid_argument(
        "calibration: lean forward and back (>= 0.02 rad) for longer; got " +
        std::to_string(fwd.size()) + " forward and " + std::to_string(back.size()) +
        " backward samples, need " + std::to_string(kMinSamples) + " each");
  LeanCalibration c;
  c.forward_max_rad = quantile(fwd, percentile);
  c.backward_max_rad = quantile(back, percentile);
  c.theta_h_max_rad = std::min(c.forward_max_rad, c.backward_max_rad);
  c.samples = theta_h_rad.size();
  return c;
}

std::string format_calibration_yaml(const LeanCalibration& c, double pivot_height_m) {
  std::ostringstream o;
  o.precision(4);
  o << std::fixed << "calibration:\n  theta_h_max_rad: " << c.theta_h_max_rad << "   # forward "
    << c.forward_max_rad << ", backward " << c.backward_max_rad << ", " << c.samples
    << " samples\n  pivot_height_m: " << pivot_height_m << "\n";
  return o.str();
}

}  // namespace satyrr::hmi
