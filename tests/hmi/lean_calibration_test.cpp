#include "satyrr/hmi/lean_calibration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace satyrr::hmi;

TEST(LeanCalibration, records_the_comfortable_maximum_of_a_lean_session) {
  // Leaning forward to 0.16 rad and back to 0.12 rad (sine), with one brief 0.4 rad spike.
  std::vector<double> s;
  for (int k = 0; k < 10000; ++k) {
    const double v = std::sin(2.0 * std::numbers::pi * 0.25 * k * 0.001);
    s.push_back(v > 0 ? 0.16 * v : 0.12 * v);
  }
  s[5000] = 0.4;
  const auto c = compute_lean_calibration(s);
  EXPECT_NEAR(c.forward_max_rad, 0.16, 0.005);
  EXPECT_NEAR(c.backward_max_rad, 0.12, 0.005);
  EXPECT_DOUBLE_EQ(c.theta_h_max_rad, c.backward_max_rad);
  EXPECT_NE(format_calibration_yaml(c, 1.0).find("theta_h_max_rad: 0.1"), std::string::npos);
}

TEST(LeanCalibration, when_operator_did_not_lean_expect_refusal) {
  std::vector<double> s(5000, 0.005);
  EXPECT_THROW(compute_lean_calibration(s), std::invalid_argument);
  LeanCalibrator rec(3);
  EXPECT_TRUE(rec.record(0.1));
  EXPECT_TRUE(rec.record(0.1));
  EXPECT_TRUE(rec.record(0.1));
  EXPECT_FALSE(rec.record(0.1)) << "no allocation past the reserved capacity";
}
