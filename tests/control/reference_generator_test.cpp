#include "satyrr/robot/control/reference_generator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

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
    // The limits bind the profile (the body's speed); the wheel's runs L thd_ref behind it.
    EXPECT_LE(std::abs(r.body_xd_mps - prev_v), cfg.reference.accel_limit_mps2 * kDt + 1e-12);
    EXPECT_LE(std::abs(r.xdd_mps2 - prev_a), 2.0 * cfg.reference.jerk_limit_mps3 * kDt)
        << "step " << i;
    EXPECT_EQ(r.xd_mps, r.body_xd_mps) << "driving: the wheel follows the profile";
    prev_v = r.body_xd_mps;
    prev_a = r.xdd_mps2;
    max_v = std::max(max_v, r.body_xd_mps);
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

TEST(ReferenceGenerator,
     acceleration_mode_integrates_acc_eqn_until_cap_and_invalid_ramps_tilt_down) {
  const sc::ControlConfig cfg = config();
  sc::ReferenceGenerator g(cfg);
  sc::ReferenceCommand c;
  c.setpoint.mode = satyrr::TeleopMode::kAcceleration;
  c.setpoint.tilt_des_rad = 1.5 * M_PI / 180.0;
  c.valid = true;
  run(g, c, 833);
  EXPECT_NEAR(g.reference().xdd_mps2, 9.81 * c.setpoint.tilt_des_rad, 1e-9)
      << "accEqn with constant tilt";
  EXPECT_GT(g.reference().tilt_rad, c.setpoint.tilt_des_rad)
      << "with reaction torque the model needs a bit more lean";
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
    EXPECT_LE(std::abs(h.reference().tilt_rad - prev),
              2.0 * cfg.reference.tilt_rate_limit_radps * kDt);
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

// Time and distance of a jerk-limited ramp from v0 to 0 (symmetric: d = v0 T / 2).
struct StopFigures {
  double time_s;
  double distance_m;
};
StopFigures expected_stop(double v0, double decel, double jerk) {
  const double t =
      v0 >= decel * decel / jerk ? v0 / decel + decel / jerk : 2.0 * std::sqrt(v0 / jerk);
  return {t, 0.5 * v0 * t};
}

// The body's profile (Reference::body_xd_mps) from 1 m/s to rest; its time (to 1 mm/s, the
// approach ends asymptotically), distance (integrated), peak deceleration and jerk.
StopFigures run_stop(const sc::ReferenceCommand& stop, double& peak_decel, double& peak_jerk) {
  sc::ReferenceGenerator g(config());
  run(g, velocity(1.0), 4 * 833);
  EXPECT_DOUBLE_EQ(g.reference().body_xd_mps, 1.0);
  double prev_a = g.reference().xdd_mps2, distance_m = 0.0;
  peak_decel = peak_jerk = 0.0;
  int n = 0;
  while (g.reference().body_xd_mps > 1e-3 && n < 10 * 833) {
    g.update(stop, g.reference().x_m, 0.0, kDt);
    distance_m += g.reference().body_xd_mps * kDt;
    peak_decel = std::max(peak_decel, -g.reference().xdd_mps2);
    peak_jerk = std::max(peak_jerk, std::abs(g.reference().xdd_mps2 - prev_a) / kDt);
    prev_a = g.reference().xdd_mps2;
    ++n;
  }
  return {n * kDt, distance_m};
}

TEST(ReferenceGenerator, stop_follows_its_profile_not_the_velocity_mode_limits) {
  for (const sc::StopProfile p :
       {sc::StopProfile{1.0, 2.0}, sc::StopProfile{2.0, 8.0}, sc::StopProfile{3.0, 4.0}}) {
    sc::ReferenceCommand stop = velocity(1.0);  // the set-point is ignored while stopping
    stop.stop = true;
    stop.profile = p;
    double decel = 0.0, jerk = 0.0;
    const StopFigures got = run_stop(stop, decel, jerk);
    const StopFigures want = expected_stop(1.0, p.decel_mps2, p.jerk_mps3);
    {
      sc::ReferenceGenerator g(config());
      run(g, velocity(1.0), 4 * 833);
      for (int i = 0; i < 300; ++i) g.update(stop, g.reference().x_m, 0.0, kDt);
      const sc::Reference& r = g.reference();
      EXPECT_NEAR(
          r.xd_mps,
          r.body_xd_mps - sc::wip_params(config().model).pendulum_length_m * r.tilt_rate_radps,
          1e-12)
          << "stopping: the wheel runs L thd behind the body";
    }
    // The lean-smoothing lag (0.03 s) delays the end by about its time constant.
    const double lag_s = config().reference.lean_smoothing_s;
    // (1 m/s for the lag's extra 0.03 m; its exponential tail to 1 mm/s takes up to ~2 tau.)
    EXPECT_NEAR(got.time_s, want.time_s + lag_s, 0.02 * want.time_s + lag_s)
        << p.decel_mps2 << " m/s^2, " << p.jerk_mps3 << " m/s^3";
    EXPECT_NEAR(got.distance_m, want.distance_m + 1.0 * lag_s, 0.02 * want.distance_m)
        << p.decel_mps2;
    EXPECT_LE(decel, p.decel_mps2 + 1e-9);
    EXPECT_LE(jerk, p.jerk_mps3 * 1.001);
  }
}

TEST(ReferenceGenerator, stop_without_profile_uses_velocity_mode_limits) {
  const sc::ControlConfig cfg = config();
  sc::ReferenceCommand stop;
  stop.stop = true;
  double decel = 0.0, jerk = 0.0;
  const StopFigures got = run_stop(stop, decel, jerk);
  const StopFigures want =
      expected_stop(1.0, cfg.reference.accel_limit_mps2, cfg.reference.jerk_limit_mps3);
  EXPECT_NEAR(got.time_s, want.time_s + cfg.reference.lean_smoothing_s,
              0.02 * want.time_s + cfg.reference.lean_smoothing_s);
  EXPECT_LE(decel, cfg.reference.accel_limit_mps2 + 1e-9);
}

TEST(ReferenceGenerator,
     speed_cap_of_zero_or_nan_holds_still_and_a_lowered_cap_follows_the_profile) {
  for (const double cap : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    sc::ReferenceGenerator g(config());
    sc::ReferenceCommand c = velocity(1.0);
    c.speed_cap_mps = cap;
    run(g, c, 833);
    EXPECT_DOUBLE_EQ(g.reference().xd_mps, 0.0) << "cap " << cap;
  }
  sc::ReferenceGenerator g(config());
  run(g, velocity(1.4), 4 * 833);
  sc::ReferenceCommand c = velocity(1.4);
  c.speed_cap_mps = 0.5;
  c.profile = {1.0, 2.0};
  double decel = 0.0;
  for (int i = 0; i < 3 * 833; ++i) {
    g.update(c, g.reference().x_m, 0.0, kDt);
    decel = std::max(decel, -g.reference().xdd_mps2);
  }
  EXPECT_DOUBLE_EQ(g.reference().xd_mps, 0.5);
  EXPECT_NEAR(decel, 1.0, 1e-6) << "the cap is approached at the profile's deceleration";
}

// A command that steps back onto the profile while the profile still accelerates toward it
// (seen in the harness, hmi-velocity-cone run 1 at t = 4.67 s: the profile 3e-5 m/s below
// the new command with 0.176 m/s^2 left). The profile's acceleration must stay jerk-limited
// there: a step in it goes through the lean-smoothing lag into a step of the jerk, i.e. a snap
// impulse, and the lean-acceleration feed-forward m_o L tilt_accel asked the wheels for
// -1116 N (-24 N m each, saturated) for one cycle, which threw the axle speed from 0.72 to
// 0.40 m/s and back up to 1.2 m/s.
TEST(
    ReferenceGenerator,
    velocity_command_stepping_back_onto_the_accelerating_profile_keeps_the_lean_acceleration_bounded) {
  const sc::ControlConfig cfg = config();
  const double j = cfg.reference.jerk_limit_mps3;
  const double tau = cfg.reference.lean_smoothing_s;
  const sc::WipParams wip = sc::wip_params(cfg.model, cfg.height.height_des_m);
  const double kappa = wip.reaction * wip.wheel_radius_m * wip.m_x() / wip.m_l();
  // A jerk-limited profile through the lag: |d jerk/dt| <= 2 j / tau (the profile's jerk
  // reversing from +j to -j), so |tilt_accel| <= (1 + kappa) 2 j / (tau g).
  const double bound = (1.0 + kappa) * 2.0 * j / (tau * wip.gravity_mps2);
  for (const double ramp_mps2 : {0.2, 0.5, 1.0}) {
    // A profile tracking a ramp runs e = a^2 / 2j + 1.5 a dt behind it; the command steps
    // back by a fraction of that, so the profile meets it with most of its acceleration.
    const double lag_mps = ramp_mps2 * ramp_mps2 / (2.0 * j) + 1.5 * ramp_mps2 * kDt;
    for (int k = 1; k <= 20; ++k) {
      const double step_back_mps = 0.05 * k * lag_mps;
      sc::ReferenceGenerator g(cfg);
      double target = 0.0, peak_tilt_accel = 0.0, prev_a = 0.0, peak_da = 0.0, peak_v = 0.0,
             target_max = 0.0;
      for (int i = 0; i < 5 * 833; ++i) {
        if (i < 833) target += ramp_mps2 * kDt;
        if (i == 833) target -= step_back_mps;
        target_max = std::max(target_max, target);
        const sc::Reference& r = g.update(velocity(target), g.reference().x_m, 0.0, kDt);
        peak_tilt_accel = std::max(peak_tilt_accel, std::abs(r.tilt_accel_radps2));
        peak_da = std::max(peak_da, std::abs(r.xdd_mps2 - prev_a));
        peak_v = std::max(peak_v, r.xd_mps);
        prev_a = r.xdd_mps2;
      }
      const std::string what = std::to_string(ramp_mps2) + " m/s^2 ramp, stepped back " +
                               std::to_string(step_back_mps) + " m/s";
      EXPECT_LE(peak_tilt_accel, bound) << what;
      EXPECT_LE(peak_da, 2.0 * j * kDt)
          << what << ": the reference's jerk stays within twice the limit";
      EXPECT_LE(peak_v, target_max) << what << ": never beyond a command that was in force";
      EXPECT_NEAR(g.reference().xd_mps, target, 1e-12) << what << ": settles on the command";
      EXPECT_DOUBLE_EQ(g.reference().xdd_mps2, 0.0) << what;
    }
  }
}
