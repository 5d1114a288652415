// The robot agent's step (safety supervisor + balance controller) over the simulated plant in
// lock-step: what the running agent does, without DDS. Each test asserts a physical outcome.
#include <gtest/gtest.h>

#include <cstdio>

#include "robot_core_sim_fixture.hpp"

namespace satyrr::robot::testing {
namespace {

constexpr double kDeg = 3.14159265358979 / 180.0;
using safety::SafetyState;

// Stands up, arms with a rising edge of arm_request at zero speed, then drives.
void arm(RobotCoreSim& sim, std::uint64_t session, std::uint32_t& seq) {
  auto idle = velocity_command(session, ++seq, 0.0, false);
  sim.run(0.5, &idle);
  ASSERT_EQ(sim.state(), SafetyState::kBalancing) << safety::to_string(sim.out().safety.reason);
  auto press = velocity_command(session, ++seq, 0.0, true);
  for (int i = 0; i < 20; ++i) {
    press.seq = ++seq;
    sim.step(&press);
  }
  ASSERT_EQ(sim.state(), SafetyState::kTeleoperated) << safety::to_string(sim.out().safety.reason);
}

TEST(RobotCoreSim, when_started_without_commands_expect_balancing_in_place) {
  RobotCoreSim sim;
  sim.run(3.0, nullptr);
  EXPECT_EQ(sim.state(), SafetyState::kBalancing) << safety::to_string(sim.out().safety.reason);
  EXPECT_LT(sim.max_abs_pitch_rad(), 2 * kDeg);
  EXPECT_LT(std::abs(sim.truth().xd_mps), 0.02);
}

// Restart is not re-enable: the robot waits damped in IDLE for the operator's enable, without
// a fault from the controller's discarded (never applied) torques, then balances on it.
TEST(RobotCoreSim,
     when_balance_start_waits_for_the_operators_enable_expect_idle_damped_no_fault_then_balancing) {
  RobotCoreSim sim(SATYRR_ROBOT_YAML, {"safety.balance_start=operator_enable"});
  sim.run(3.0, nullptr);
  EXPECT_EQ(sim.state(), SafetyState::kIdle) << safety::to_string(sim.out().safety.reason);
  EXPECT_EQ(sim.out().safety.motor_mode, safety::MotorMode::kDamped);
  sim.inputs().operator_present = true;
  sim.inputs().operator_sample.session_id = 0xE;
  sim.step(nullptr);  // the HMI's first sample: the baseline
  sim.inputs().operator_sample.enable_count = 1;
  sim.step(nullptr);
  EXPECT_EQ(sim.state(), SafetyState::kBalancing) << safety::to_string(sim.out().safety.reason);
  EXPECT_EQ(sim.out().safety.reason, safety::SafetyReason::kOperatorEnable);
  sim.run(2.0, nullptr);
  EXPECT_EQ(sim.state(), SafetyState::kBalancing) << safety::to_string(sim.out().safety.reason);
  EXPECT_LT(sim.max_abs_pitch_rad(), 2 * kDeg);
}

TEST(RobotCoreSim, when_armed_and_commanded_1_mps_expect_tracking_balanced) {
  RobotCoreSim sim;
  std::uint32_t seq = 0;
  arm(sim, 7, seq);
  for (int i = 0; i < 833 * 4; ++i) {
    auto c = velocity_command(7, ++seq, 1.0);
    sim.step(&c);
  }
  EXPECT_EQ(sim.state(), SafetyState::kTeleoperated) << safety::to_string(sim.out().safety.reason);
  EXPECT_NEAR(sim.truth().xd_mps, 1.0, 0.05);
  EXPECT_LT(sim.max_abs_pitch_rad(), 15 * kDeg);
}

TEST(RobotCoreSim, when_commands_stop_while_driving_expect_safe_stop_and_standstill_balanced) {
  RobotCoreSim sim;
  std::uint32_t seq = 0;
  arm(sim, 7, seq);
  for (int i = 0; i < 833 * 3; ++i) {
    auto c = velocity_command(7, ++seq, 1.0);
    sim.step(&c);
  }
  ASSERT_GT(sim.truth().xd_mps, 0.9);
  // The stream stops: the last command ages on.
  auto last = velocity_command(7, seq, 1.0);
  const std::int64_t stop_ns = sim.now_ns();
  double safe_stop_after_s = -1.0;
  for (int i = 0; i < 833 * 4; ++i) {
    sim.step(&last, static_cast<double>(sim.now_ns() - stop_ns) * 1e-9);
    if (safe_stop_after_s < 0 && sim.state() == SafetyState::kSafeStop) {
      safe_stop_after_s = static_cast<double>(sim.now_ns() - stop_ns) * 1e-9;
    }
  }
  ASSERT_GT(safe_stop_after_s, 0.0) << "never entered safe-stop";
  EXPECT_LT(safe_stop_after_s, 0.1 + 0.005);
  EXPECT_LT(std::abs(sim.truth().xd_mps), 0.05);
  EXPECT_LT(sim.max_abs_pitch_rad(), 10 * kDeg);
  EXPECT_FALSE(sim.out().safety.motor_mode == safety::MotorMode::kDamped);
}

// The ideal jerk-limited ramp from v0 to 0 (deceleration a, jerk j): speed at time t.
double ideal_stop_speed(double v0, double a, double j, double t) {
  if (v0 < a * a / j) a = std::sqrt(v0 * j);  // triangular: a is never reached
  const double t1 = a / j, total = v0 / a + a / j;
  if (t <= 0.0) return v0;
  if (t >= total) return 0.0;
  if (t < t1) return v0 - 0.5 * j * t * t;
  if (t < total - t1) return v0 - 0.5 * a * t1 - a * (t - t1);
  const double left = total - t;
  return 0.5 * j * left * left;
}

struct StopFigures {
  double time_s = 0.0;      // to |v| below the standstill threshold, for good
  double distance_m = 0.0;  // travelled by then
};

// What the profile gives to the same threshold.
StopFigures ideal_stop(double v0, double a, double j, double threshold_mps) {
  StopFigures f;
  const double dt = 1e-5;
  for (double t = 0.0; t < 30.0; t += dt) {
    const double v = ideal_stop_speed(v0, a, j, t);
    if (v < threshold_mps) {
      f.time_s = t;
      return f;
    }
    f.distance_m += v * dt;
  }
  return f;
}

// The body's CoM (at L = h + com_above_hip along the hip-wheel line): speed and position.
double body_speed_mps(const RobotCoreSim& sim) {
  const sim::PlantState p = sim.truth();
  const double len = p.height_m + sim.plant().model().com_above_hip_m;
  return p.xd_mps + len * std::cos(p.pitch_rad) * p.pitch_rate_radps;
}
double body_position_m(const RobotCoreSim& sim) {
  const sim::PlantState p = sim.truth();
  return p.x_m + (p.height_m + sim.plant().model().com_above_hip_m) * std::sin(p.pitch_rad);
}

// Drives at 1 m/s, then `trigger` starts a stop; from the step the supervisor entered
// `stop_state`: the time until the body's (CoM's) speed first fell below the threshold, the
// distance the body travelled until it came to rest (end of the balancing phase: motors
// damped or 4 s), and the largest |speed| after that first crossing (sway, rebound). The
// profile is the body's: the wheel runs ahead while the body leans back (the pendulum's
// non-minimum phase), see reference_generator.hpp.
struct MeasuredStop {
  StopFigures figures;
  double rebound_mps = 0.0;
};
template <class Trigger>
MeasuredStop measure_stop(RobotCoreSim& sim, SafetyState stop_state, Trigger trigger,
                          double& v_at_entry) {
  std::uint32_t seq = 0;
  arm(sim, 7, seq);
  for (int i = 0; i < 833 * 4; ++i) {
    auto c = velocity_command(7, ++seq, 1.0);
    sim.step(&c);
  }
  EXPECT_NEAR(sim.truth().xd_mps, 1.0, 0.03);
  const double threshold = 0.05;  // safety.standstill_speed_mps
  const std::int64_t trigger_ns = sim.now_ns();
  auto last = velocity_command(7, seq, 1.0);
  std::int64_t entry_ns = -1, still_ns = -1;
  double entry_x = 0.0;
  MeasuredStop m;
  for (int i = 0; i < 833 * 4 && sim.out().safety.motor_mode == safety::MotorMode::kBalancing;
       ++i) {
    trigger(sim, last, static_cast<double>(sim.now_ns() - trigger_ns) * 1e-9);
    if (entry_ns < 0 && sim.state() == stop_state) {
      entry_ns = sim.now_ns();
      entry_x = body_position_m(sim);
      v_at_entry = body_speed_mps(sim);
    }
    if (entry_ns < 0) continue;
    if (still_ns < 0 && std::abs(body_speed_mps(sim)) < threshold) still_ns = sim.now_ns();
    if (still_ns >= 0) m.rebound_mps = std::max(m.rebound_mps, std::abs(body_speed_mps(sim)));
    m.figures.distance_m = body_position_m(sim) - entry_x;
  }
  EXPECT_GE(entry_ns, 0) << "never entered " << safety::to_string(stop_state);
  EXPECT_GE(still_ns, 0) << "never came to a standstill";
  m.figures.time_s = static_cast<double>(still_ns - entry_ns) * 1e-9;
  return m;
}

TEST(RobotCoreSim, when_commands_stop_at_1_mps_expect_safe_stop_time_and_distance_of_its_profile) {
  RobotCoreSim sim;
  const auto& cfg = sim.config().safety;
  double v0 = 0.0;
  const MeasuredStop m = measure_stop(
      sim, SafetyState::kSafeStop,
      [](RobotCoreSim& s, const CommandSample& last, double age_s) { s.step(&last, age_s); }, v0);
  const StopFigures& got = m.figures;
  const StopFigures want = ideal_stop(v0, cfg.safe_stop_decel_mps2, cfg.safe_stop_jerk_mps3, 0.05);
  std::printf(
      "SAFE_STOP from %.3f m/s (%.1f m/s^2, %.1f m/s^3): %.3f s, %.3f m, rebound %.3f m/s; profile "
      "%.3f s, "
      "%.3f m\n",
      v0, cfg.safe_stop_decel_mps2, cfg.safe_stop_jerk_mps3, got.time_s, got.distance_m,
      m.rebound_mps, want.time_s, want.distance_m);
  EXPECT_LT(m.rebound_mps, 0.1) << "stopped, not swaying on";
  EXPECT_NEAR(got.time_s, want.time_s, 0.1 * want.time_s);
  EXPECT_NEAR(got.distance_m, want.distance_m, 0.1 * want.distance_m);
  EXPECT_LT(sim.max_abs_pitch_rad(), 15 * kDeg);
}

TEST(RobotCoreSim,
     when_estopped_at_1_mps_expect_controlled_stop_time_and_distance_of_the_estop_profile) {
  RobotCoreSim sim;
  const auto& cfg = sim.config().safety;
  double v0 = 0.0;
  int seq = 1000;
  const MeasuredStop m = measure_stop(
      sim, SafetyState::kEstopped,
      [&](RobotCoreSim& s, const CommandSample& last, double) {
        s.inputs().local_estop = true;
        auto c = last;  // the operator keeps commanding 1 m/s: the e-stop wins
        c.seq = static_cast<std::uint32_t>(++seq);
        s.step(&c);
      },
      v0);
  const StopFigures& got = m.figures;
  const StopFigures want = ideal_stop(v0, cfg.estop_decel_mps2, cfg.estop_jerk_mps3, 0.05);
  std::printf(
      "E-stop from %.3f m/s (%.1f m/s^2, %.1f m/s^3): %.3f s, %.3f m, rebound %.3f m/s; profile "
      "%.3f s, "
      "%.3f m\n",
      v0, cfg.estop_decel_mps2, cfg.estop_jerk_mps3, got.time_s, got.distance_m, m.rebound_mps,
      want.time_s, want.distance_m);
  EXPECT_LT(m.rebound_mps, 0.1) << "stopped, not swaying on";
  EXPECT_NEAR(got.time_s, want.time_s, 0.1 * want.time_s);
  EXPECT_NEAR(got.distance_m, want.distance_m, 0.1 * want.distance_m);
  EXPECT_LT(sim.max_abs_pitch_rad(), 25 * kDeg);
}

TEST(RobotCoreSim, when_link_degrades_at_1_mps_expect_speed_brought_down_to_the_degraded_cap) {
  RobotCoreSim sim;
  const double cap = sim.config().safety.degraded_speed_cap_mps;
  ASSERT_DOUBLE_EQ(cap, 0.5);
  std::uint32_t seq = 0;
  arm(sim, 7, seq);
  for (int i = 0; i < 833 * 4; ++i) {
    auto c = velocity_command(7, ++seq, 1.0);
    sim.step(&c);
  }
  ASSERT_NEAR(sim.truth().xd_mps, 1.0, 0.03);
  sim.inputs().link.rx.received = 1000;
  sim.inputs().link.rx.lost = 400;
  sim.inputs().link.rx.loss_percent_window = 30.0;
  double max_after_s = 0.0;
  // 2.5 s at the cap (the wheel position is tracked beyond the firmware's range, so the
  // distance is not what limits it).
  for (int i = 0; i < 833 * 5 / 2; ++i) {
    auto c = velocity_command(7, ++seq, 1.0);
    sim.step(&c);
    ASSERT_EQ(sim.state(), SafetyState::kDegraded) << safety::to_string(sim.out().safety.reason);
    if (i > 833 * 3 / 2) max_after_s = std::max(max_after_s, body_speed_mps(sim));
  }
  std::printf("DEGRADED: speed %.3f m/s (body max %.3f after 1.5 s), cap %.2f m/s, at x %.2f m\n",
              sim.truth().xd_mps, max_after_s, cap, sim.truth().x_m);
  EXPECT_LE(max_after_s, cap * 1.03) << "the cap, within the balancing sway";
  EXPECT_NEAR(sim.truth().xd_mps, cap, 0.02);
}

// E-stop at 1 m/s, the operator still commanding 1 m/s; runs until the plant lay still on
// the ground for 1 s (or 12 s). Phases seen: balancing while stopping, lowered at damping.
struct EstopOutcome {
  double damped_after_s = -1.0;  // e-stop -> motors damped
  double speed_at_damp_mps = 0.0;
  double height_at_damp_m = 0.0;
  double lowering_seen_after_s = -1.0;
  double impact_speed_mps = 0.0;  // the plant's: body CoM speed at ground contact
  bool fell_balancing = false;
};
EstopOutcome estop_at_1_mps(const std::vector<std::string>& overrides) {
  RobotCoreSim sim(SATYRR_ROBOT_YAML, overrides);
  std::uint32_t seq = 0;
  arm(sim, 7, seq);
  for (int i = 0; i < 833 * 4; ++i) {
    auto c = velocity_command(7, ++seq, 1.0);
    sim.step(&c);
  }
  EXPECT_NEAR(sim.truth().xd_mps, 1.0, 0.03);
  EstopOutcome o;
  const std::int64_t t0 = sim.now_ns();
  sim.inputs().local_estop = true;
  for (int i = 0; i < 833 * 12 && sim.plant().ground_impacts() == 0; ++i) {
    auto c = velocity_command(7, ++seq, 1.0);
    sim.step(&c);
    const double t = static_cast<double>(sim.now_ns() - t0) * 1e-9;
    if (o.lowering_seen_after_s < 0 && sim.out().safety.lower_body) o.lowering_seen_after_s = t;
    if (o.damped_after_s < 0 && sim.out().safety.motor_mode == safety::MotorMode::kDamped) {
      o.damped_after_s = t;
      o.speed_at_damp_mps = sim.truth().xd_mps;
      o.height_at_damp_m = sim.truth().height_m;
    }
  }
  for (int i = 0; i < 833 * 2; ++i) sim.step(nullptr);  // lie down
  o.impact_speed_mps = sim.plant().peak_impact_speed_mps();
  o.fell_balancing = sim.fell_balancing();
  EXPECT_EQ(sim.state(), SafetyState::kEstopped);
  return o;
}

TEST(
    RobotCoreSim,
    when_estopped_at_1_mps_expect_stop_lower_then_damp_and_a_softer_ground_impact_than_immediate_damping) {
  const EstopOutcome settle = estop_at_1_mps({});
  // The same start, cut at once (estop_max_stop_s 0: what an e-stop did before).
  const EstopOutcome cut = estop_at_1_mps({"safety.estop_max_stop_s=0"});
  std::printf(
      "e-stop at 1 m/s, settle then cut: lowering after %.2f s, damped after %.2f s at %.3f m/s, "
      "height %.3f m; ground impact %.2f m/s\n",
      settle.lowering_seen_after_s, settle.damped_after_s, settle.speed_at_damp_mps,
      settle.height_at_damp_m, settle.impact_speed_mps);
  std::printf(
      "e-stop at 1 m/s, immediate damp: damped after %.3f s at %.3f m/s, height %.3f m; ground "
      "impact %.2f m/s "
      "(ratio %.2f)\n",
      cut.damped_after_s, cut.speed_at_damp_mps, cut.height_at_damp_m, cut.impact_speed_mps,
      settle.impact_speed_mps / cut.impact_speed_mps);
  ASSERT_GT(settle.lowering_seen_after_s, 0.0) << "never lowered";
  ASSERT_GT(settle.damped_after_s, settle.lowering_seen_after_s) << "damped only after lowering";
  EXPECT_LT(std::abs(settle.speed_at_damp_mps), 0.05) << "stopped before the cut";
  EXPECT_LT(settle.height_at_damp_m, 0.12)
      << "lowered to the settle height (control.height.min_height_m 0.10)";
  EXPECT_FALSE(settle.fell_balancing) << "no fall before damping";
  EXPECT_LT(cut.damped_after_s, 0.01);
  ASSERT_GT(cut.impact_speed_mps, 0.0);
  ASSERT_GT(settle.impact_speed_mps, 0.0) << "a damped robot still topples, from low";
  EXPECT_LE(settle.impact_speed_mps, 0.7 * cut.impact_speed_mps);
}

}  // namespace
}  // namespace satyrr::robot::testing
