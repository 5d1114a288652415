#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "hmi_test_config.hpp"
#include "satyrr/hmi/hmi_pipeline.hpp"
#include "satyrr/hmi_sim/simulated_pilot.hpp"

using namespace satyrr::hmi;
using satyrr::hmi_sim::PilotBodyParams;
using satyrr::hmi_sim::PilotScript;
using satyrr::hmi_sim::SimulatedPilot;

namespace {
constexpr double kDt = 0.001;
constexpr std::int64_t kDtNs = 1'000'000;

// Runs pilot + pipeline in lock-step; `each` sees the output of every step.
template <typename F>
void run(HmiPipeline& p, SimulatedPilot& pilot, int steps, F&& each, HmiStepInput in = {}) {
  HmiStepOutput out;
  for (int k = 0; k < steps; ++k) {
    const std::int64_t now = (k + 1) * kDtNs;
    in.raw = pilot.raw_sample(now, now);
    in.now_mono_ns = now;
    p.step(in, kDt, out);
    pilot.set_actuator_forces(out.actuator_force_n[0], out.actuator_force_n[1]);
    pilot.advance(kDt);
    each(k, out);
  }
}
}  // namespace

TEST(TorsoKinematics,
     forward_solution_inverts_the_lengths_and_jacobian_matches_finite_differences) {
  TorsoKinematics kin(shipped_hmi_config().torso);
  for (double px : {-0.12, 0.0, 0.08, 0.15}) {
    for (double g : {-0.3, 0.0, 0.2}) {
      const Eigen::Vector2d q(px, g);
      Eigen::Vector2d est = Eigen::Vector2d::Zero();
      ASSERT_TRUE(kin.solve(kin.lengths(q), est));
      EXPECT_NEAR((est - q).norm(), 0.0, 1e-9);
      const double e = 1e-6;
      for (int j = 0; j < 2; ++j) {
        Eigen::Vector2d dq = Eigen::Vector2d::Zero();
        dq(j) = e;
        const Eigen::Vector2d fd = (kin.lengths(q + dq) - kin.lengths(q - dq)) / (2 * e);
        EXPECT_NEAR((fd - kin.jacobian(q).col(j)).norm(), 0.0, 1e-7);
      }
    }
  }
  Eigen::Vector2d q;
  EXPECT_FALSE(kin.solve(Eigen::Vector2d(0.2, 0.6), q))
      << "lengths outside the stroke must be refused";
}

TEST(TorsoSpring, actuator_forces_never_exceed_100_n) {
  auto cfg = shipped_hmi_config();
  cfg.pilot.spring.stiffness_px_npm = 3000.0;  // stiff enough to saturate inside the workspace
  TorsoForceRenderer r(cfg.pilot.spring, cfg.actuators);
  TorsoKinematics kin(cfg.torso);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> px(-0.2, 0.2), g(-0.4, 0.4), v(-2.0, 2.0),
      ff(-300.0, 300.0);
  int saturated = 0;
  for (int k = 0; k < 20000; ++k) {
    const Eigen::Vector2d q(px(rng), g(rng));
    const auto f = r.step(q, {v(rng), v(rng)}, kin.jacobian(q), {ff(rng), ff(rng)}, true, 0.001);
    ASSERT_LE(f.actuator_force_n.cwiseAbs().maxCoeff(), 100.0 + 1e-9) << "at step " << k;
    if (f.saturation_scale < 1.0) ++saturated;
  }
  EXPECT_GT(saturated, 1000) << "the test must actually reach the limit";
}

TEST(TorsoSpring, damped_spring_never_adds_energy_to_a_passive_torso) {
  auto cfg = shipped_hmi_config();
  HmiPipeline pipeline(cfg);
  PilotBodyParams body;
  body.active = false;
  for (double start_px : {0.05, 0.18}) {  // 0.18 m saturates the actuators at 500 N/m
    SimulatedPilot pilot(cfg, body, PilotScript{}.then(0.0, 0.0));
    HmiPipeline p(cfg);
    // Bring the spring fully in at rest, then release the torso from start_px.
    run(p, pilot, 1200, [](int, const HmiStepOutput&) {});
    pilot.set_state({start_px, 0.1}, {0.0, 0.0});
    const double k = cfg.pilot.spring.stiffness_px_npm,
                 kg = cfg.pilot.spring.stiffness_gamma_nmprad;
    const double v0 = 0.5 * k * start_px * start_px + 0.5 * kg * 0.01;
    double delivered = 0.0, max_delivered = 0.0;
    Eigen::Vector2d q_prev = pilot.q();
    run(p, pilot, 4000, [&](int, const HmiStepOutput&) {
      // Energy the device delivered to the torso over the step: tau . dq.
      delivered += pilot.device_tau().dot(pilot.q() - q_prev);
      q_prev = pilot.q();
      max_delivered = std::max(max_delivered, delivered);
      ASSERT_LE(pilot.kinetic_energy_j(), v0 * 1.001)
          << "kinetic energy above the stored spring energy";
    });
    EXPECT_LE(max_delivered, v0 * 1.001)
        << "the device returned more energy than its spring stored";
    EXPECT_LT(pilot.kinetic_energy_j() + 0.5 * k * pilot.q()(0) * pilot.q()(0), 0.05 * v0)
        << "damping must dissipate the released energy (start " << start_px << " m)";
  }
}

TEST(TorsoSpring, forces_ramp_in_on_enable_and_out_on_disable_or_device_fault_without_steps) {
  auto cfg = shipped_hmi_config();
  HmiPipeline p(cfg);
  SimulatedPilot pilot(cfg, PilotBodyParams{}, PilotScript{}.then(0.0, 0.08));
  double prev = 0.0, max_step = 0.0;
  HmiStepInput in;
  auto track = [&](int, const HmiStepOutput& o) {
    max_step = std::max(max_step, std::fabs(o.actuator_force_n[0] - prev));
    prev = o.actuator_force_n[0];
  };
  run(p, pilot, 3000, track, in);
  EXPECT_GT(std::fabs(prev), 20.0) << "spring should hold the leaning pilot";
  in.actuators_enable = false;
  run(p, pilot, 1000, track, in);
  EXPECT_EQ(prev, 0.0);
  in.actuators_enable = true;
  run(p, pilot, 3000, track, in);
  // Device fault: samples stop being valid.
  HmiStepOutput out;
  for (int k = 0; k < 800; ++k) {
    in.raw.valid = false;
    in.now_mono_ns += kDtNs;
    p.step(in, kDt, out);
    max_step = std::max(max_step, std::fabs(out.actuator_force_n[0] - prev));
    prev = out.actuator_force_n[0];
    EXPECT_EQ(out.setpoint.mode, satyrr::TeleopMode::kStop);
    EXPECT_EQ(out.stop_reason, StopReason::kDeviceFault);
  }
  EXPECT_EQ(prev, 0.0);
  EXPECT_LT(max_step, 0.5) << "force changed by more than 0.5 N in one 1 ms step";
}

TEST(ForceFeedbackHook, a_feedback_sample_changes_the_force_within_limits_and_stale_ramps_out) {
  auto cfg = shipped_hmi_config();
  cfg.force_feedback.renderer = ForceFeedbackConfig::Renderer::kDirect;
  HmiPipeline p(cfg);
  SimulatedPilot pilot(cfg, PilotBodyParams{}, PilotScript{}.then(0.0, 0.0));
  HmiStepInput in;
  in.feedback.driving = true;  // the robot is driven: the feedback may render
  HmiStepOutput base;
  run(
      p, pilot, 1500, [&](int, const HmiStepOutput& o) { base = o; }, in);
  // Robot pushes the operator forward with 40 N (stamped fresh at every step).
  std::int64_t now = 1500 * kDtNs;
  HmiStepOutput out;
  double max_abs = 0.0;
  for (int k = 0; k < 600; ++k) {
    now += kDtNs;
    in.raw = pilot.raw_sample(now, now);
    in.now_mono_ns = now;
    in.force_feedback = {true, true, now, {40.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
    p.step(in, kDt, out);
    max_abs = std::max(
        max_abs, std::max(std::fabs(out.actuator_force_n[0]), std::fabs(out.actuator_force_n[1])));
  }
  const Eigen::Matrix2d jt =
      p.kinematics().jacobian({out.torso_px_m, out.torso_gamma_rad}).transpose();
  const Eigen::Vector2d tau =
      jt * Eigen::Vector2d(out.actuator_force_n[0], out.actuator_force_n[1]);
  EXPECT_DOUBLE_EQ(out.feedback_ramp, 1.0);
  EXPECT_GT(tau(0), 30.0) << "feedback force F_x should be rendered (spring near rest)";
  EXPECT_LE(max_abs, 100.0);
  // Huge feedback: still within limits.
  in.force_feedback.force_n[0] = 5000.0;
  in.force_feedback.receive_stamp_mono_ns = now + kDtNs;
  in.now_mono_ns = now + kDtNs;
  p.step(in, kDt, out);
  EXPECT_LE(std::max(std::fabs(out.actuator_force_n[0]), std::fabs(out.actuator_force_n[1])),
            100.0);
  // Stale: the sample's stamp stops advancing; after max_age the feedback ramps out.
  in.force_feedback.force_n[0] = 40.0;
  double prev_ramp = 1.0;
  for (int k = 0; k < 500; ++k) {
    in.now_mono_ns += kDtNs;
    in.raw = pilot.raw_sample(in.now_mono_ns, in.now_mono_ns);
    p.step(in, kDt, out);
    EXPECT_LE(out.feedback_ramp, prev_ramp);
    EXPECT_GE(out.feedback_ramp, prev_ramp - kDt / cfg.force_feedback.ramp_out_s - 1e-12)
        << "stepped out";
    prev_ramp = out.feedback_ramp;
  }
  EXPECT_EQ(out.feedback_ramp, 0.0);
  // Invalid sample: not rendered.
  in.force_feedback.valid = false;
  in.force_feedback.receive_stamp_mono_ns = in.now_mono_ns;
  p.step(in, kDt, out);
  EXPECT_EQ(out.feedback_ramp, 0.0);
}

TEST(HmiConfig, shipped_config_validates_and_the_pipeline_refuses_a_bad_one_built_in_code) {
  const HmiConfig shipped = shipped_hmi_config();
  EXPECT_NO_THROW(shipped.validate());
  HmiConfig c = shipped;
  c.actuators.max_force_n = 200.0;
  try {
    HmiPipeline p(c);
    FAIL() << "200 N exceeds the actuators' 100 N";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "actuators.max_force_n: must be in (0, 100] (got 200)");
  }
  c = shipped;
  c.plate.cells[2].axis = Eigen::Vector3d(0.0, 0.0, 1.2);
  EXPECT_THROW(HmiPipeline{c}, std::invalid_argument);
  c = shipped;
  c.torso.max_length_m[1] = 0.2;  // below its min_length_m
  EXPECT_THROW(HmiPipeline{c}, std::invalid_argument);
}
