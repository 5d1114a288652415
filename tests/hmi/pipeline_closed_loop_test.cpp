#include <gtest/gtest.h>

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

struct Trace {
  std::vector<HmiStepOutput> out;
};

Trace run_script(const HmiConfig& cfg, const PilotScript& script, double duration_s,
                 PilotBodyParams body = {}) {
  HmiPipeline p(cfg);
  SimulatedPilot pilot(cfg, body, script);
  Trace t;
  const int steps = static_cast<int>(duration_s / kDt);
  t.out.resize(static_cast<std::size_t>(steps));
  HmiStepInput in;
  for (int k = 0; k < steps; ++k) {
    const std::int64_t now = (k + 1) * kDtNs;
    in.raw = pilot.raw_sample(now, now);
    in.now_mono_ns = now;
    p.step(in, kDt, t.out[static_cast<std::size_t>(k)]);
    const auto& o = t.out[static_cast<std::size_t>(k)];
    pilot.set_actuator_forces(o.actuator_force_n[0], o.actuator_force_n[1]);
    pilot.advance(kDt);
  }
  return t;
}

const HmiStepOutput& at(const Trace& t, double s) {
  return t.out[static_cast<std::size_t>(s / kDt) - 1];
}
}  // namespace

TEST(PipelineClosedLoop, scripted_lean_gives_the_velocity_the_mapping_predicts_then_stops) {
  const auto cfg = shipped_hmi_config("pilot_b");
  PilotBodyParams body;
  body.cell_noise_v = 0.001;
  // Lean 0.10 m: V(0.10) = 10 (0.10 - 0.06) + 0.2 = 0.6 m/s.
  const auto t = run_script(cfg, PilotScript::lean_hold_stop(0.10, 1.0, 3.0), 7.0, body);
  EXPECT_EQ(at(t, 0.9).setpoint.mode, satyrr::TeleopMode::kVelocity);
  EXPECT_NEAR(at(t, 0.9).setpoint.forward_velocity_mps, 0.0, 1e-12)
      << "standing upright is inside the dead band";
  const auto& hold = at(t, 3.8);
  EXPECT_NEAR(hold.torso_px_m, 0.10, 0.003)
      << "pilot should have reached its lean against the spring";
  EXPECT_NEAR(hold.setpoint.forward_velocity_mps, cfg.pilot.velocity(hold.torso_px_m), 1e-12);
  EXPECT_NEAR(hold.setpoint.forward_velocity_mps, 0.6, 0.03);
  EXPECT_FALSE(hold.nobody_on_plate);
  EXPECT_NEAR(hold.wrench.force_n.z(), 75.0 * 9.81, 5.0);
  // Quasi-static CoP: c_x = p_x + h tau_x / (m g); the spring's pull-back moves it behind p_x.
  const TorsoKinematics kin(cfg.torso);
  const Eigen::Vector2d tau = kin.jacobian({hold.torso_px_m, hold.torso_gamma_rad}).transpose() *
                              Eigen::Vector2d(hold.actuator_force_n[0], hold.actuator_force_n[1]);
  EXPECT_LT(tau(0), -30.0);
  EXPECT_NEAR(hold.cop_x_m, hold.torso_px_m + 1.0 * tau(0) / (75.0 * 9.81), 0.002);
  EXPECT_GT(std::fabs(hold.actuator_force_n[0]), 10.0) << "spring pushes back on the lean";
  EXPECT_LE(std::fabs(hold.actuator_force_n[0]), 100.0);
  // Human-like lag: 0.2 s after the script's step the command is still well below target.
  EXPECT_LT(at(t, 1.2).setpoint.forward_velocity_mps, 0.3);
  EXPECT_NEAR(at(t, 6.9).setpoint.forward_velocity_mps, 0.0, 1e-12) << "upright again: stop";
}

TEST(PipelineClosedLoop, scripted_tilt_gives_the_acceleration_command_and_its_derivatives) {
  const auto cfg = shipped_hmi_config("pilot_a");
  // theta_H = 0.10 rad: T(0.10) = alpha (0.10 - 0.02), alpha = 0.02618 / 0.13.
  const double px = std::tan(0.10) * cfg.pilot.pivot_height_m;
  const auto t = run_script(cfg, PilotScript{}.then(0.0, 0.0).then(0.5, px, 0.2), 4.0);
  const auto& o = at(t, 3.9);
  EXPECT_EQ(o.setpoint.mode, satyrr::TeleopMode::kAcceleration);
  EXPECT_NEAR(o.theta_h_rad, 0.10, 0.003);
  EXPECT_NEAR(o.setpoint.tilt_des_rad, 0.02618 / 0.13 * 0.08, 0.001);
  EXPECT_NEAR(o.setpoint.tilt_des_rate_radps, 0.0, 1e-3);
  EXPECT_NEAR(o.setpoint.yaw_rate_radps, cfg.pilot.yaw(o.torso_gamma_rad), 1e-12);
  EXPECT_GT(o.setpoint.yaw_rate_radps, 0.5) << "twisting left 0.2 rad commands a left yaw rate";
  double peak_rate = 0.0;
  for (const auto& s : t.out) peak_rate = std::max(peak_rate, s.setpoint.tilt_des_rate_radps);
  EXPECT_GT(peak_rate, 0.005) << "leaning in must show a positive tilt rate";
}

TEST(PipelineClosedLoop, when_pilot_steps_off_the_plate_expect_stop_and_spring_kept) {
  const auto cfg = shipped_hmi_config("pilot_b");
  const auto t = run_script(cfg, PilotScript{}.then(0.0, 0.12).then(2.0, 0.12, 0.0, false), 3.0);
  EXPECT_GT(at(t, 1.9).setpoint.forward_velocity_mps, 0.5);
  const auto& off = at(t, 2.5);
  EXPECT_TRUE(off.nobody_on_plate);
  EXPECT_EQ(off.setpoint.mode, satyrr::TeleopMode::kStop);
  EXPECT_EQ(off.stop_reason, StopReason::kNobodyOnPlate);
  EXPECT_EQ(off.setpoint.forward_velocity_mps, 0.0);
  EXPECT_DOUBLE_EQ(off.spring_ramp, 1.0) << "the HMI's own devices are fine: the spring stays";
}

TEST(PipelineClosedLoop, cop_source_drives_the_mapping_from_the_force_plate) {
  auto cfg = shipped_hmi_config("pilot_b");
  cfg.pilot.source = InputSource::kForcePlate;
  cfg.pilot.spring.stiffness_px_npm = 100.0;  // a soft spring: its pull-back shifts the CoP less
  const auto t = run_script(cfg, PilotScript{}.then(0.0, 0.0).then(0.5, 0.10), 4.0);
  const auto& o = at(t, 3.9);
  EXPECT_EQ(o.source, InputSource::kForcePlate);
  EXPECT_TRUE(o.cop_valid);
  EXPECT_NEAR(o.p_x_input_m, o.cop_x_m - cfg.plate.home_cop_x_m, 1e-12);
  EXPECT_NEAR(o.setpoint.forward_velocity_mps, cfg.pilot.velocity(o.cop_x_m), 1e-12);
  EXPECT_GT(o.setpoint.forward_velocity_mps, 0.2);
}

TEST(PipelineClosedLoop, joystick_source_maps_axes_and_a_disconnect_stops) {
  const auto cfg = shipped_hmi_config("pilot_b");
  HmiPipeline p(cfg);
  SimulatedPilot pilot(cfg, PilotBodyParams{}, PilotScript{}.then(0.0, 0.0));
  auto c2 = cfg;
  c2.pilot.source = InputSource::kJoystick;
  HmiPipeline pj(c2);
  HmiStepInput in;
  in.raw = pilot.raw_sample(kDtNs, kDtNs);
  in.now_mono_ns = kDtNs;
  in.joystick = {true, 1.0, -0.5};
  HmiStepOutput o;
  pj.step(in, kDt, o);
  EXPECT_EQ(o.setpoint.mode, satyrr::TeleopMode::kVelocity);
  EXPECT_DOUBLE_EQ(o.setpoint.forward_velocity_mps, 1.0);
  EXPECT_LT(o.setpoint.yaw_rate_radps, 0.0);
  in.joystick.connected = false;
  pj.step(in, kDt, o);
  EXPECT_EQ(o.setpoint.mode, satyrr::TeleopMode::kStop);
  EXPECT_EQ(o.stop_reason, StopReason::kJoystickDisconnected);
  EXPECT_EQ(o.setpoint.forward_velocity_mps, 0.0);
}
