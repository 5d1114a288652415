// Closed-loop simulation: BalanceController on the lock-step plant (label sim). Each test
// asserts a physical outcome on the plant's ground truth.
#include <gtest/gtest.h>

#include <cmath>

#include "closed_loop.hpp"

using namespace satyrr::test;

namespace {
constexpr double kDeg = M_PI / 180.0;
}

TEST(BalanceSim,
     when_started_at_5deg_pitch_expect_settled_below_half_degree_within_2s_inside_torque_limits) {
  ss::SimConfig sim = default_sim();
  sim.initial_pitch_rad = 5.0 * kDeg;
  ClosedLoop loop(default_control(), sim);
  loop.run(3.0, stop_command());
  const double settle_s =
      loop.last_time_outside([](const Sample& s) { return s.truth.pitch_rad; }, 0.5 * kDeg);
  EXPECT_LT(settle_s, 2.0) << "|pitch| last above 0.5 deg at t = " << settle_s << " s";
  EXPECT_LE(loop.sim().plant().peak_requested_torque_nm(), 24.0)
      << "a motor was asked for more than its 24 N m peak";
  EXPECT_FALSE(loop.ever_wheel_saturated());
  EXPECT_FALSE(loop.ever_fallen());
}

TEST(BalanceSim, when_paper_k_started_at_5deg_pitch_expect_balanced) {
  ss::SimConfig sim = default_sim();
  sim.initial_pitch_rad = 5.0 * kDeg;
  ClosedLoop loop(paper_k_control(), sim);
  loop.run(4.0, stop_command());
  EXPECT_LT(std::abs(loop.trace.back().truth.pitch_rad), 0.5 * kDeg)
      << "paper K must stabilise the simulated robot";
  EXPECT_LT(std::abs(loop.trace.back().truth.xd_mps), 0.05);
  EXPECT_FALSE(loop.ever_fallen());
}

namespace {

void expect_velocity_step_tracked(const sc::ControlConfig& control, double settle_limit_s,
                                  const char* what) {
  ClosedLoop loop(control, default_sim());
  loop.run(0.2, stop_command());
  const double t0 = loop.trace.back().t_s;
  loop.run(5.0, velocity_command(1.0));
  const double settle_s =
      loop.last_time_outside(
          [](const Sample& s) { return s.t_s < 0.2 ? 0.0 : s.truth.xd_mps - 1.0; }, 0.05) -
      t0;
  EXPECT_LT(settle_s, settle_limit_s)
      << what << ": xd last outside 1.0 m/s +- 5 % at " << settle_s << " s after the step";
  // Non-minimum phase: the wheel goes backwards before it goes forward.
  double min_x = 0.0;
  for (const auto& s : loop.trace) {
    if (s.truth.x_m > 0.01) break;
    min_x = std::min(min_x, s.truth.x_m);
  }
  EXPECT_LT(min_x, 0.0) << what << ": the wheel must first move backwards (non-minimum phase)";
  EXPECT_LT(loop.max_abs_pitch_rad(), 0.3) << what << ": balanced throughout";
  EXPECT_FALSE(loop.ever_fallen()) << what;
  EXPECT_LE(loop.sim().plant().peak_requested_torque_nm(), 24.0) << what;
  std::printf(
      "%s: settled at %.3f s, min x_w %.4f m, max |pitch| %.2f deg, max wheel torque %.2f N m\n",
      what, settle_s, min_x, loop.max_abs_pitch_rad() / kDeg, loop.max_abs_wheel_torque_nm());
}

}  // namespace

TEST(BalanceSim,
     when_default_lqr_commanded_1mps_expect_within_5pct_in_2s_after_moving_backwards_first) {
  expect_velocity_step_tracked(default_control(), 2.0, "default LQR");
}

TEST(BalanceSim, when_paper_k_commanded_1mps_expect_within_5pct_in_3s_balanced) {
  expect_velocity_step_tracked(paper_k_control(), 3.0, "paper K");
}

TEST(BalanceSim, when_tilt_1p5deg_commanded_expect_acceleration_g_theta_until_speed_cap) {
  ClosedLoop loop(default_control(), default_sim());
  sc::ReferenceCommand c;
  c.setpoint.mode = satyrr::TeleopMode::kAcceleration;
  c.setpoint.tilt_des_rad = 1.5 * kDeg;
  c.valid = true;
  loop.run(8.0, c);
  // Least-squares slope of the true wheel velocity over 1..4.5 s (before the 1.4 m/s cap).
  double n = 0, st = 0, sv = 0, stt = 0, stv = 0;
  for (const auto& s : loop.trace) {
    if (s.t_s < 1.0 || s.t_s > 4.5) continue;
    n += 1;
    st += s.t_s;
    sv += s.truth.xd_mps;
    stt += s.t_s * s.t_s;
    stv += s.t_s * s.truth.xd_mps;
  }
  const double slope = (n * stv - st * sv) / (n * stt - st * st);
  const double expected = 9.81 * c.setpoint.tilt_des_rad;
  EXPECT_NEAR(slope, expected, 0.15 * expected)
      << "xdd should be g * theta_R^des = " << expected << " m/s^2";
  EXPECT_NEAR(loop.trace.back().truth.xd_mps, 1.4, 0.05) << "speed must end at the cap";
  EXPECT_LT(loop.max_abs_pitch_rad(), 0.1);
  EXPECT_FALSE(loop.ever_fallen());
  std::printf("acceleration mode: xdd %.4f m/s^2 (g theta = %.4f), final xd %.3f m/s\n", slope,
              expected, loop.trace.back().truth.xd_mps);
}

TEST(BalanceSim, when_2mps_commanded_expect_capped_at_top_speed_and_balanced) {
  ClosedLoop loop(default_control(), default_sim());
  loop.run(5.0, velocity_command(2.0));
  double max_v = 0.0, max_ref = 0.0;
  bool speed_limited = false;
  for (const auto& s : loop.trace) {
    max_v = std::max(max_v, s.truth.xd_mps);
    max_ref = std::max(max_ref, s.status.reference.xd_mps);
    speed_limited = speed_limited || s.status.speed_limited;
  }
  std::printf(
      "2 m/s command: max xd %.3f m/s, max xd_des %.3f m/s, speed limited %d, max wheel torque "
      "%.2f\n",
      max_v, max_ref, speed_limited, loop.max_abs_wheel_torque_nm());
  EXPECT_LT(max_v, 1.4 * 1.05) << "top speed 1.4 m/s exceeded";
  EXPECT_NEAR(loop.trace.back().truth.xd_mps, 1.4, 0.05);
  EXPECT_TRUE(loop.trace.back().status.reference.speed_capped);
  EXPECT_LT(loop.max_abs_pitch_rad(), 0.3);
  EXPECT_FALSE(loop.ever_fallen());
}

TEST(BalanceSim, when_pushed_with_3Ns_impulse_expect_recovered) {
  ClosedLoop loop(default_control(), default_sim());
  loop.run(1.0, stop_command());
  loop.sim().plant().set_external_body_force(30.0);  // 30 N for 0.1 s on the body CoM
  loop.run(0.1, stop_command());
  loop.sim().plant().set_external_body_force(0.0);
  loop.run(3.0, stop_command());
  const auto& end = loop.trace.back().truth;
  EXPECT_FALSE(loop.ever_fallen());
  EXPECT_LT(std::abs(end.pitch_rad), 0.5 * kDeg) << "pitch must settle after the push";
  EXPECT_LT(std::abs(end.xd_mps), 0.05) << "the robot must come to rest";
  EXPECT_LT(std::abs(end.x_m), 0.3) << "and return near its station";
  std::printf("push: max |pitch| %.2f deg, final x %.3f m\n", loop.max_abs_pitch_rad() / kDeg,
              end.x_m);
}

TEST(BalanceSim, when_plant_mass_and_inertia_differ_20pct_expect_balanced_and_tracking) {
  for (const double mass : {0.8, 1.2}) {
    for (const double inertia : {0.8, 1.2}) {
      ss::SimConfig sim = default_sim();
      sim.mass_scale = mass;
      sim.inertia_scale = inertia;
      sim.initial_pitch_rad = 3.0 * kDeg;
      ClosedLoop loop(default_control(), sim);
      loop.run(1.0, stop_command());
      loop.run(4.0, velocity_command(1.0));
      EXPECT_FALSE(loop.ever_fallen()) << "mass x" << mass << " inertia x" << inertia;
      EXPECT_LT(loop.max_abs_pitch_rad(), 0.3) << "mass x" << mass << " inertia x" << inertia;
      EXPECT_NEAR(loop.trace.back().truth.xd_mps, 1.0, 0.05)
          << "mass x" << mass << " inertia x" << inertia;
    }
  }
}

TEST(BalanceSim, when_yaw_rate_commanded_expect_turning_at_that_rate_and_height_held) {
  ClosedLoop loop(default_control(), default_sim());
  loop.run(3.0, velocity_command(0.5, 0.8));
  const auto& end = loop.trace.back();
  EXPECT_NEAR(end.truth.yaw_rate_radps, 0.8, 0.08) << "yaw rate tracked";
  EXPECT_NEAR(end.truth.xd_mps, 0.5, 0.05);
  EXPECT_NEAR(end.truth.height_m, 0.22, 0.005) << "height PD with gravity compensation holds h";
  EXPECT_FALSE(loop.ever_fallen());
}

TEST(BalanceSim, when_command_goes_invalid_expect_no_jump_and_still_balanced) {
  ClosedLoop loop(default_control(), default_sim());
  loop.run(3.0, velocity_command(1.0));
  sc::ReferenceCommand lost = velocity_command(-1.0);
  lost.valid = false;
  loop.run(1.0, lost);
  EXPECT_NEAR(loop.trace.back().truth.xd_mps, 1.0, 0.05)
      << "invalid command: velocity reference held";
  loop.run(3.0, stop_command());
  EXPECT_NEAR(loop.trace.back().truth.xd_mps, 0.0, 0.05) << "stop ramps down";
  EXPECT_FALSE(loop.ever_fallen());
}

// The pilot's velocity command steps back onto the reference profile while the profile still
// accelerates toward it (the harness's hmi-velocity-cone run 1 at t = 4.67 s). Before the
// reference kept that jerk-limited, the lean-acceleration feed-forward saturated the wheels
// for one cycle and the axle speed jumped by 0.3 m/s within 1.2 ms.
TEST(
    BalanceSim,
    when_command_steps_back_onto_the_accelerating_profile_expect_no_wheel_torque_spike_or_axle_speed_jump) {
  ClosedLoop loop(default_control(), default_sim());
  loop.run(1.0, stop_command());
  const double dt = default_control().loop_period_s;
  double target = 0.0;
  for (int i = 0; i < 833; ++i) {  // ramp 0.5 m/s^2: the profile runs ~0.063 m/s behind
    target += 0.5 * dt;
    loop.step(velocity_command(target));
  }
  const std::size_t from = loop.trace.size();
  loop.run(2.0, velocity_command(target - 0.03));
  double max_torque = 0.0, max_dv = 0.0;
  for (std::size_t k = from; k < loop.trace.size(); ++k) {
    const auto& s = loop.trace[k];
    max_torque = std::max(
        {max_torque, std::abs(s.status.wheel_torque_nm[0]), std::abs(s.status.wheel_torque_nm[1])});
    max_dv = std::max(max_dv, std::abs(s.truth.xd_mps - loop.trace[k - 1].truth.xd_mps));
  }
  // Before: 24 N m (saturated) and 0.24 m/s; the jerk-limited reversal of the profile asks
  // for ~1.3 N m and 0.02 m/s (its lean-acceleration feed-forward is bounded, see
  // reference_generator.hpp).
  EXPECT_LT(max_torque, 2.5) << "no feed-forward spike";
  EXPECT_LT(max_dv, 0.05) << "axle speed change within one 1.2 ms cycle";
  EXPECT_FALSE(loop.ever_wheel_saturated());
  EXPECT_NEAR(loop.trace.back().truth.xd_mps, target - 0.03, 0.02);
  std::printf(
      "step back onto the profile: max |wheel torque| %.3f N m, max axle speed change per cycle "
      "%.4f m/s\n",
      max_torque, max_dv);
}

TEST(BalanceSim, lock_step_runs_are_bit_identical) {
  ss::SimConfig sim = default_sim();
  sim.initial_pitch_rad = 2.0 * kDeg;
  ClosedLoop a(default_control(), sim), b(default_control(), sim);
  a.run(1.0, velocity_command(0.7, 0.3));
  b.run(1.0, velocity_command(0.7, 0.3));
  EXPECT_EQ(a.trace.back().truth.x_m, b.trace.back().truth.x_m);
  EXPECT_EQ(a.trace.back().truth.pitch_rad, b.trace.back().truth.pitch_rad);
  EXPECT_EQ(a.trace.back().truth.yaw_rad, b.trace.back().truth.yaw_rad);
}
