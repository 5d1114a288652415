#pragma once
// Calibration of the operator's comfortable maximum lean (paper Sec. VI-C: theta_H^max "is
// determined by the user's comfort prior to the start of the experiments and is fixed").
// The operator leans forward and back as far as is comfortable for a few seconds; the
// result is a high percentile of |theta_H| on each side (robust to a brief over-lean), and
// the profile's calibration.theta_h_max_rad is the smaller side (the mappings are odd).
//
// CLI use (hmi_agent --calibrate): construct a LeanCalibrator with the capacity for the
// session (allocates once), call record(out.theta_h_rad) every step while the plate is
// occupied, then result() and format_calibration_yaml() to print the profile lines.
#include <span>
#include <string>
#include <vector>

namespace satyrr::hmi {

struct LeanCalibration {
  double forward_max_rad = 0.0;
  double backward_max_rad = 0.0;  // positive magnitude
  double theta_h_max_rad = 0.0;   // min of both: the value for the profile
  std::size_t samples = 0;
};

// Throws std::invalid_argument when fewer than 100 samples lean to either side by at
// least 0.02 rad (the operator did not lean) or the percentile is outside (0.5, 1].
LeanCalibration compute_lean_calibration(std::span<const double> theta_h_rad,
                                         double percentile = 0.95);
std::string format_calibration_yaml(const LeanCalibration& c, double pivot_height_m);

class LeanCalibrator {
 public:
  explicit LeanCalibrator(std::size_t capacity) { samples_.reserve(capacity); }
  bool record(double theta_h_rad) noexcept {  // false once full
    if (samples_.size() == samples_.capacity()) return false;
    samples_.push_back(theta_h_rad);
    return true;
  }
  LeanCalibration result(double percentile = 0.95) const {
    return compute_lean_calibration(samples_, percentile);
  }

 private:
  std::vector<double> samples_;
};

}  // namespace satyrr::hmi
