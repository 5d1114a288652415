#include "satyrr/robot/control/reference_generator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace sc = satyrr::robot::control;

namespace {

constexpr double kDt = 1.0 / 833.0;

sc::ReferenceCommand velocity(double v, double yaw_rate = 0.0) {
  sc::ReferenceCommand c;
  c.setpoint.mode = satyrr::TeleopMode::kVelocity;
  c.setpoint.forward_velocity_mps = v;
  c.setpoint.yaw_rate_radps = yaw_rate;
  c.valid = true;
  return c;
}

sc::ControlConfig config() { return sc::default_control_config(sc::RobotModel{}); }

// Runs n steps with the estimate following the reference exactly.
void run(sc::ReferenceGenerator& g, const sc::ReferenceCommand& c, int n) {
  for (int i = 0; i < n; ++i) g.update(c, g.reference().x_m, g.reference().yaw_rad, kDt);
}

}  // namespace

TEST(ReferenceGenerator, velocity_mode_respects_accel_and_jerk_limits_and_does_not_overshoot) {
  const sc::ControlConfig cfg = config();
  sc::ReferenceGenerator g(cfg);
  double prev_v = 0.0, prev_a = 0.0, max_v = 0.0, integral_m = 0.0;
  for (int i = 0; i < 3 * 833; ++i) {
    const sc::Reference& r = g.update(velocity(1.0), g.reference().x_m, 0.0, kDt);
    integral_m += r.xd_mps * kDt;
    EXPECT_LE(std::abs(r.xd_mps - prev_v), cfg.reference.accel_limit_mps2 * kDt + 1e-12);
    EXPECT_LE(std::abs(r.xdd_mps2 - prev_a), 2.0 * cfg.reference.jerk_limit_mps3 * kDt) << "step " << i;
    prev_v = r.xd_mps;
    prev_a = r.xdd_mps2;
    max_v = std::max(max_v, r.xd_mps);
  }
  EXPECT_DOUBLE_EQ(g.reference().xd_mps, 1.0);
  EXPECT_LE(max_v, 1.0);
  EXPECT_NEAR(g.reference().x_m, integral_m, 1e-9) << "x_des integrates xd_des";
}

TEST(ReferenceGenerator, velocity_above_top_speed_is_capped_and_supervisor_cap_lowers_it) {
  sc::ReferenceGenerator g(config());
  run(g, velocity(2.0), 4 * 833);
  EXPECT_DOUBLE_EQ(g.reference().xd_mps, 1.4);
  EXPECT_TRUE(g.reference().speed_capped);
  sc::ReferenceCommand c = velocity(2.0);
  c.speed_cap_mps = 0.5;
  const double before = g.reference().xd_mps;
  g.update(c, g.reference().x_m, 0.0, kDt);
  EXPECT_LT(before - g.reference().xd_mps, 0.01) << "a lowered cap must ramp, not jump";
  run(g, c, 3 * 833);
  EXPECT_DOUBLE_EQ(g.reference().xd_mps, 0.5);
}

TEST(ReferenceGenerator, invalid_or_nan_command_never_makes_the_reference_jump) {
  sc::ReferenceGenerator g(config());
  run(g, velocity(1.0, 0.5), 2 * 833);
  const sc::Reference before = g.reference();
  sc::ReferenceCommand bad = velocity(-1.0, -0.5);
  bad.valid = false;
  run(g, bad, 833);
  EXPECT_DOUBLE_EQ(g.reference().xd_mps, before.xd_mps) << "invalid command: velocity target held";
  EXPECT_DOUBLE_EQ(g.reference().yaw_rate_radps, before.yaw_rate_radps);
  sc::ReferenceCommand nan = velocity(std::numeric_limits<double>::quiet_NaN());
  run(g, nan, 10);
  EXPECT_DOUBLE_EQ(g.reference().xd_mps, before.xd_mps) << "NaN command counts as invalid";
  EXPECT_TRUE(std::isfinite(g.reference().x_m));
}

TEST(ReferenceGenerator, acceleration_mode_integrates_acc_eqn_until_cap_and_invalid_ramps_tilt_down) {
  const sc::ControlConfig cfg = config();
  sc::ReferenceGenerator g(cfg);
  sc::ReferenceCommand c;
  c.setpoint.mode = satyrr::TeleopMode::kAcceleration;
  c.setpoint.tilt_des_rad = 1.5 * M_PI / 180.0;
  c.valid = true;
  run(g, c, 833);
  EXPECT_NEAR(g.reference().xdd_mps2, 9.81 * c.setpoint.tilt_des_rad, 1e-9) << "accEqn with constant tilt";
  EXPECT_GT(g.reference().tilt_rad, c.setpoint.tilt_des_rad) << "with reaction torque the model needs a bit more lean";
  run(g, c, 10 * 833);
  EXPECT_NEAR(g.reference().xd_mps, 1.4, 1e-9) << "integrated speed capped";
  EXPECT_TRUE(g.reference().speed_capped);
  EXPECT_NEAR(g.reference().tilt_rad, 0.0, 1e-9) << "at the cap the tilt reference returns to 0";
  // Invalid: the tilt ramps to 0 at the tilt rate limit, never a jump.
  sc::ReferenceGenerator h(cfg);
  run(h, c, 833);
  c.valid = false;
  double prev = h.reference().tilt_rad;
  for (int i = 0; i < 833; ++i) {
    h.update(c, h.reference().x_m, 0.0, kDt);
    EXPECT_LE(std::abs(h.reference().tilt_rad - prev), 2.0 * cfg.reference.tilt_rate_limit_radps * kDt);
    prev = h.reference().tilt_rad;
  }
  EXPECT_NEAR(h.reference().tilt_rad, 0.0, 1e-12);
  EXPECT_GT(h.reference().xd_mps, 0.2) << "the reached speed is held";
}

TEST(ReferenceGenerator, position_and_yaw_references_are_dragged_along_not_wound_up) {
  const sc::ControlConfig cfg = config();
  sc::ReferenceGenerator g(cfg);
  for (int i = 0; i < 3 * 833; ++i) g.update(velocity(1.0, 1.0), 0.0, 0.0, kDt);  // robot stuck
  EXPECT_LE(g.reference().x_m, cfg.reference.max_position_error_m + 1e-12);
  EXPECT_LE(g.reference().yaw_rad, cfg.yaw.max_error_rad + 1e-12);
}
