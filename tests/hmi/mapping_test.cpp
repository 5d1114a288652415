#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "satyrr/hmi/hmi_config_yaml.hpp"
#include "satyrr/hmi/piecewise_mapping.hpp"
#include "satyrr/hmi/tilt_derivative_filter.hpp"

using satyrr::config::ConfigSection;
using satyrr::hmi::TiltDerivativeFilter;
using satyrr::hmi::TiltMap;
using satyrr::hmi::TwoSlopeMap;

namespace {

TwoSlopeMap velocity_map(const std::string& yaml) {
  auto s = ConfigSection::load_string(yaml, "v.yaml");
  return satyrr::hmi::parse_two_slope_map(s, {"p_db_m", "p_swp_m", "p_max_m", "xdot_max_mps"});
}

const char* kPilotB =
    "p_db_m: 0.01\nalpha_1: 4.0\np_swp_m: 0.06\nalpha_2: 10.0\nxdot_max_mps: 1.0\n";

}  // namespace

TEST(VelocityMapping, c_swp_and_p_max_are_derived_for_continuity) {
  const auto m = velocity_map(kPilotB);
  EXPECT_NEAR(m.c_swp, 4.0 * (0.06 - 0.01), 1e-12);
  EXPECT_NEAR(m.input_max, 0.06 + (1.0 - 0.2) / 10.0, 1e-12);
}

TEST(VelocityMapping, is_continuous_at_every_switch_point) {
  const auto m = velocity_map(kPilotB);
  const double eps = 1e-9;
  for (double sign : {1.0, -1.0}) {
    for (double u : {m.dead_band, m.switch_point, m.input_max}) {
      const double below = m(sign * (u - eps));
      const double above = m(sign * (u + eps));
      EXPECT_NEAR(below, above, 1e-7) << "jump at |u| = " << u;
    }
  }
  EXPECT_NEAR(m(m.switch_point), m.c_swp, 1e-12);
  EXPECT_NEAR(m(m.input_max - eps), m.output_max, 1e-7);
}

TEST(VelocityMapping, is_odd_monotone_with_dead_band_and_saturation) {
  const auto m = velocity_map(kPilotB);
  double prev = -1e9;
  for (int i = -3000; i <= 3000; ++i) {
    const double u = 0.0001 * i;
    EXPECT_DOUBLE_EQ(m(-u), -m(u)) << "u=" << u;
    EXPECT_GE(m(u), prev - 1e-12) << "not monotone at u=" << u;
    prev = m(u);
    if (std::fabs(u) < m.dead_band) {
      EXPECT_EQ(m(u), 0.0);
    }
    if (std::fabs(u) >= m.input_max) {
      EXPECT_DOUBLE_EQ(std::fabs(m(u)), 1.0);
    }
  }
  EXPECT_NEAR(m(0.03), 4.0 * 0.02, 1e-12);
  EXPECT_NEAR(m(0.10), 10.0 * 0.04 + 0.2, 1e-12);
  EXPECT_NEAR(m(-0.10), -(10.0 * 0.04 + 0.2), 1e-12);  // the printed eq. would give -0.2
  EXPECT_EQ(m(std::nan("")), 0.0);
}

TEST(VelocityMapping, alpha_2_is_derived_when_p_max_is_given) {
  const auto m =
      velocity_map("p_db_m: 0.01\nalpha_1: 5.0\np_swp_m: 0.05\np_max_m: 0.13\nxdot_max_mps: 1.4\n");
  EXPECT_NEAR(m.slope_2, (1.4 - 0.2) / 0.08, 1e-12);
  EXPECT_NEAR(m(0.13 - 1e-9), 1.4, 1e-6);
}

TEST(TiltMapping, is_continuous_odd_with_dead_band_and_saturation) {
  auto s = ConfigSection::load_string("theta_db_rad: 0.02\ntheta_r_max_rad: 0.02618\n", "a.yaml");
  const TiltMap m = satyrr::hmi::parse_tilt_map(s, 0.15);
  EXPECT_NEAR(m.slope, 0.02618 / 0.13, 1e-12);
  EXPECT_EQ(m(0.019), 0.0);
  EXPECT_NEAR(m(0.02 + 1e-9), 0.0, 1e-9);
  EXPECT_NEAR(m(0.15 - 1e-9), m(0.15 + 1e-9), 1e-9);
  EXPECT_DOUBLE_EQ(m(0.4), 0.02618);
  for (int i = -300; i <= 300; ++i) EXPECT_DOUBLE_EQ(m(-0.001 * i), -m(0.001 * i));
}

TEST(TiltDerivativeFilter, derivatives_of_a_slow_sine_match_the_analytic_ones) {
  TiltDerivativeFilter f(10.0);
  const double w = 2.0 * std::numbers::pi * 0.5, a = 0.02, dt = 0.001;
  double max_rate_err = 0.0, max_acc_err = 0.0;
  for (int k = 1; k <= 6000; ++k) {
    const double t = k * dt;
    const auto d = f.step(a * std::sin(w * t), dt);
    if (t > 2.0) {
      // A 10 Hz critically damped filter delays a 0.5 Hz sine by about 2/w_c = 32 ms.
      const double td = t - 2.0 / (2.0 * std::numbers::pi * 10.0);
      max_rate_err = std::max(max_rate_err, std::fabs(d.rate_radps - a * w * std::cos(w * td)));
      max_acc_err = std::max(max_acc_err, std::fabs(d.accel_radps2 + a * w * w * std::sin(w * td)));
    }
  }
  EXPECT_LT(max_rate_err, 0.02 * a * w) << "first derivative off";
  EXPECT_LT(max_acc_err, 0.05 * a * w * w) << "second derivative off";
}

TEST(TiltDerivativeFilter, a_step_gives_bounded_smooth_derivatives_and_settles) {
  TiltDerivativeFilter f(5.0);
  double peak_rate = 0.0;
  satyrr::hmi::TiltDerivatives d;
  for (int k = 0; k < 3000; ++k) {
    d = f.step(0.02, 0.001);
    peak_rate = std::max(peak_rate, d.rate_radps);
  }
  EXPECT_NEAR(d.tilt_rad, 0.02, 1e-6);
  EXPECT_NEAR(d.rate_radps, 0.0, 1e-5);
  // Critically damped: peak rate = u * w / e.
  EXPECT_NEAR(peak_rate, 0.02 * 2.0 * std::numbers::pi * 5.0 / std::numbers::e, 0.02 * 0.05 * 31.4);
}
