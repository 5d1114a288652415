// Force feedback on the HMI side (label unit): the gate's conditions (operator switch, robot
// driven, freshness), its slew limit, the HMI passivity port in the pipeline, and the
// simulated pilot's balance reflex.
#include <gtest/gtest.h>

#include <cmath>

#include "satyrr/hmi/force_feedback_renderer.hpp"
#include "satyrr/hmi_sim/balance_reflex.hpp"

using namespace satyrr::hmi;

namespace {
constexpr double kDt = 0.001;
constexpr std::int64_t kDtNs = 1'000'000;

ForceFeedbackConfig direct(double gain) {
  ForceFeedbackConfig c;
  c.renderer = ForceFeedbackConfig::Renderer::kDirect;
  c.gain = gain;
  return c;
}
ForceFeedbackInput sample(double force_n, std::int64_t now) {
  ForceFeedbackInput in;
  in.present = true;
  in.valid = true;
  in.receive_stamp_mono_ns = now;
  in.force_n[0] = force_n;
  return in;
}
}  // namespace

TEST(ForceFeedbackGate, renders_gain_times_the_estimate_only_while_driven_and_switched_on) {
  const ForceFeedbackConfig c = direct(2.0);
  auto renderer = make_force_feedback_renderer(c);
  ForceFeedbackGate gate(c);
  FeedbackConditions cond;
  cond.operator_enable = true;
  cond.driving = false;
  std::int64_t now = 0;
  Eigen::Vector2d tau;
  for (int i = 0; i < 500; ++i) {
    now += kDtNs;
    tau = gate.step(*renderer, sample(10.0, now), {0, 0}, cond, now, kDt);
  }
  EXPECT_EQ(tau(0), 0.0) << "robot not driven";
  EXPECT_EQ(gate.scaled()(0), 20.0) << "the scaled estimate is known all the same";
  cond.driving = true;
  for (int i = 0; i < 500; ++i) {
    now += kDtNs;
    tau = gate.step(*renderer, sample(10.0, now), {0, 0}, cond, now, kDt);
  }
  EXPECT_NEAR(tau(0), 20.0, 1e-9) << "ramped in: gain 2 x 10 N";
  cond.operator_enable = false;
  for (int i = 0; i < 500; ++i) {
    now += kDtNs;
    tau = gate.step(*renderer, sample(10.0, now), {0, 0}, cond, now, kDt);
  }
  EXPECT_EQ(tau(0), 0.0) << "the operator switched it off: ramped out";
}

TEST(ForceFeedbackGate, the_rendered_force_is_slew_limited) {
  ForceFeedbackConfig c = direct(1.0);
  c.ramp_in_s = 0.0;  // a step in: only the slew limit shapes it
  c.max_rate_n_per_s = 200.0;
  auto renderer = make_force_feedback_renderer(c);
  ForceFeedbackGate gate(c);
  FeedbackConditions cond{true, true, 0.0};
  std::int64_t now = 0;
  double prev = 0.0;
  for (int i = 0; i < 300; ++i) {
    now += kDtNs;
    const double f = gate.step(*renderer, sample(40.0, now), {0, 0}, cond, now, kDt)(0);
    EXPECT_LE(f - prev, 200.0 * kDt + 1e-12);
    prev = f;
  }
  EXPECT_NEAR(prev, 40.0, 1e-9) << "reached after 0.2 s";
}

TEST(BalanceReflex, leans_against_an_unexpected_push_and_ignores_its_own_spring) {
  satyrr::hmi_sim::BalanceReflexParams p;
  p.enabled = true;
  satyrr::hmi_sim::BalanceReflex own(p, 400.0, 60.0);
  // Leaning 5 cm forward on the spring: the device pushes back -20 N, all expected.
  for (int i = 0; i < 1000; ++i) own.step(-400.0 * 0.05, 0.05, 0.0, kDt);
  EXPECT_NEAR(own.lean_m(), 0.0, 1e-9);
  // Upright, a 10 N forward push (the rendered feedback): leans 3 cm back after the lag.
  satyrr::hmi_sim::BalanceReflex pushed(p, 400.0, 60.0);
  pushed.step(10.0, 0.0, 0.0, kDt);
  EXPECT_GT(pushed.lean_m(), -0.001) << "no instant reaction (latency 0.12 s)";
  for (int i = 0; i < 1000; ++i) pushed.step(10.0, 0.0, 0.0, kDt);
  EXPECT_NEAR(pushed.lean_m(), -0.03, 1e-4);
  for (int i = 0; i < 1000; ++i) pushed.step(100.0, 0.0, 0.0, kDt);
  EXPECT_NEAR(pushed.lean_m(), -0.06, 1e-9) << "capped at max_lean_m";
  satyrr::hmi_sim::BalanceReflex off({}, 400.0, 60.0);
  EXPECT_EQ(off.step(10.0, 0.0, 0.0, kDt), 0.0) << "disabled by default";
}
