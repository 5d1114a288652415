// Force feedback end to end (issue 19, label loopback): both agents as processes, the
// simulated robot pushed on its body CoM (devices.inject.push_*: plant time since start), the
// robot's disturbance estimate on ForceFeedback, rendered by the HMI on the simulated pilot's
// torso. Figures come from the agents' exit summaries (force_feedback: sections).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <thread>

#include "system_fixture.hpp"

namespace satyrr::testing {
namespace {

namespace msg = satyrr::wire;
using std::chrono::milliseconds;

// The deployed HMI devices file with the direct renderer at `gain` (or none) and the pilot's
// balance reflex on or off.
std::string devices_file(SystemFixture& sys, const std::string& name, double gain, bool feedback,
                         bool reflex) {
  std::string d = read_file(SATYRR_CONFIG_DIR "/hmi_devices.yaml");
  const auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = d.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) d.replace(at, from.size(), to);
  };
  if (feedback) replace("renderer: none", "renderer: direct");
  replace("gain: 1.0", "gain: " + std::to_string(gain));
  if (reflex)
    replace("enabled: false             # leans against",
            "enabled: true              # leans against");
  const std::string path = sys.dir() + "/" + name;
  write_file(path, d);
  return path;
}

std::vector<std::string> push_args(double force_n, double after_s, double period_s,
                                   double duration_s = 0.5) {
  return {"--set", "devices.inject.push_n=" + std::to_string(force_n),
          "--set", "devices.inject.push_after_s=" + std::to_string(after_s),
          "--set", "devices.inject.push_duration_s=" + std::to_string(duration_s),
          "--set", "devices.inject.push_period_s=" + std::to_string(period_s)};
}

TEST(ForceFeedbackSystem,
     when_the_robot_is_pushed_expect_the_hmi_to_render_gain_times_the_estimate_with_its_latency) {
  SystemFixture sys(SATYRR_TEST_DOMAIN_ID);
  constexpr double kGain = 2.0;
  const std::string devices = devices_file(sys, "hmi_devices_ff.yaml", kGain, true, false);
  // 10 N for 0.5 s every 2 s from 6 s on (the robot armed and driven by then).
  auto robot = sys.start_robot(push_args(10.0, 6.0, 2.0));
  auto hmi = sys.start_hmi({"--set", "devices_file=" + devices, "--set", "goal.enabled=false"});
  ASSERT_GE(sys.wait_state(msg::SAFETY_STATE_TELEOPERATED, 20.0).t_s, 0.0);
  std::this_thread::sleep_for(milliseconds(9000));  // >= 4 pushes
  hmi->signal(SIGTERM);
  EXPECT_EQ(hmi->wait(10), 0);
  robot->signal(SIGTERM);
  robot->wait(15);
  for (const auto& h : sys.observer().hmi_states()) {
    EXPECT_LE(std::abs(h.actuator_force_n[0]), 100.0);
    EXPECT_LE(std::abs(h.actuator_force_n[1]), 100.0);
  }
  const YAML::Node rf =
      YAML::LoadFile(sys.dir() + "/robot_summary.yaml")["robot_agent"]["force_feedback"];
  const YAML::Node hf =
      YAML::LoadFile(sys.dir() + "/hmi_summary.yaml")["hmi_agent"]["force_feedback"];
  const auto published = rf["published"].as<std::uint64_t>();
  const double scaled = hf["max_abs_scaled_estimate_n"].as<double>();
  const double rendered = hf["max_abs_force_n"].as<double>();
  const double rms = hf["tracking_rms_n"].as<double>();
  const double p50 = hf["latency_ms"]["p50"].as<double>();
  const double p99 = hf["latency_ms"]["p99"].as<double>();
  const auto samples = hf["rendered_samples"].as<std::uint64_t>();
  std::printf(
      "force feedback loopback: robot published %llu samples; HMI rendered %llu; gain x estimate "
      "max %.2f N, "
      "rendered max %.2f N, tracking RMS %.2f N over %llu steps; latency robot sample -> HMI "
      "render p50 %.3f ms, "
      "p99 %.3f ms, max %.3f ms; HMI port E_in %.3f J E_out %.3f J dissipated %.3f J min W %.3f "
      "J\n",
      static_cast<unsigned long long>(published), static_cast<unsigned long long>(samples), scaled,
      rendered, rms, hf["tracking_steps"].as<unsigned long long>(), p50, p99,
      hf["latency_ms"]["max"].as<double>(), hf["energy_in_j"].as<double>(),
      hf["energy_out_j"].as<double>(), hf["dissipated_j"].as<double>(),
      hf["min_observed_energy_j"].as<double>());
  EXPECT_GT(published, 200U * 10U) << "250 Hz for more than 10 s";
  EXPECT_GT(samples, 1000U);
  // The largest sample: gain x (push + the estimate's noise and overshoot, ~1.5 N in the sim test).
  EXPECT_GE(scaled, 0.85 * kGain * 10.0) << "gain x the 10 N push";
  EXPECT_LE(scaled, 1.3 * kGain * 10.0) << "gain x the 10 N push";
  EXPECT_GE(rendered, 0.85 * scaled) << "the HMI renders the scaled estimate";
  EXPECT_LE(rendered, 1.05 * scaled);
  EXPECT_LT(rms, 0.1 * kGain * 10.0) << "rendered follows gain x estimate (ramped in)";
  EXPECT_LT(p99, 20.0) << "loopback: robot sample -> HMI render";
  EXPECT_GT(p50, 0.0);
}

struct ExcursionRun {
  double excursion_m = 0.0;  // max |x - x_before| from the push on (RobotState position)
  double min_p_x_m = 0.0;    // the pilot's most backward lean (HmiState p_x input)
  bool fell = false;
};

// One run: pushed once with 10 N for 0.5 s at 7 s of the robot's plant time (lock-step at the
// real-time loop rate: ~ wall time since its start); the pilot stands (goal off) with its
// reflex. Excursion: the largest |x - x_0| from 0.5 s before to 3 s after the push, x_0 the
// median position over the second before that window (RobotState, the observer's clock).
constexpr double kExcursionPushN = 10.0;
constexpr double kExcursionPushS = 2.0;

ExcursionRun excursion_run(int domain, bool feedback) {
  SystemFixture sys(domain);
  const std::string devices = devices_file(sys, "hmi_devices_ff.yaml", 2.0, feedback, true);
  const double t_start = sys.observer().now_s();
  auto robot = sys.start_robot(push_args(kExcursionPushN, 7.0, 0.0, kExcursionPushS));
  auto hmi = sys.start_hmi({"--set", "devices_file=" + devices, "--set", "goal.enabled=false"});
  EXPECT_GE(sys.wait_state(msg::SAFETY_STATE_TELEOPERATED, 6.0).t_s, 0.0)
      << "driven before the push";
  while (sys.observer().now_s() < t_start + 12.0) std::this_thread::sleep_for(milliseconds(50));
  hmi->signal(SIGTERM);
  EXPECT_EQ(hmi->wait(10), 0);
  robot->signal(SIGTERM);
  robot->wait(15);
  const YAML::Node rs = YAML::LoadFile(sys.dir() + "/robot_summary.yaml")["robot_agent"];
  ExcursionRun r;
  r.fell = rs["balance"]["fell"].as<bool>();
  std::vector<double> before;
  for (const auto& s : sys.observer().robot_states()) {
    if (s.t_s > t_start + 5.5 && s.t_s < t_start + 6.5) before.push_back(s.position_m);
  }
  EXPECT_FALSE(before.empty());
  std::sort(before.begin(), before.end());
  const double x0 = before.empty() ? 0.0 : before[before.size() / 2];
  for (const auto& s : sys.observer().robot_states()) {
    if (s.t_s > t_start + 6.5 && s.t_s < t_start + 11.0)
      r.excursion_m = std::max(r.excursion_m, std::abs(s.position_m - x0));
  }
  for (const auto& h : sys.observer().hmi_states()) {
    if (h.t_s > t_start + 6.5 && h.t_s < t_start + 10.0)
      r.min_p_x_m = std::min(r.min_p_x_m, h.p_x_input_m);
  }
  return r;
}

TEST(ForceFeedbackSystem,
     with_the_reacting_pilot_the_push_excursion_is_smaller_with_feedback_than_without) {
  // Fast DDS refuses domain ids above 232: the runs take this test's domain one after the other.
  const ExcursionRun with = excursion_run(SATYRR_TEST_DOMAIN_ID, true);
  const ExcursionRun without = excursion_run(SATYRR_TEST_DOMAIN_ID, false);
  std::printf(
      "push %.0f N x %.1f s, reflex pilot: excursion with feedback (gain 2) %.3f m (lean down to "
      "%.3f m), "
      "without %.3f m (lean down to %.3f m)\n",
      kExcursionPushN, kExcursionPushS, with.excursion_m, with.min_p_x_m, without.excursion_m,
      without.min_p_x_m);
  EXPECT_FALSE(with.fell);
  EXPECT_FALSE(without.fell);
  EXPECT_GT(without.excursion_m, 0.01) << "the push moved the robot";
  EXPECT_LT(with.excursion_m, without.excursion_m);
}

}  // namespace
}  // namespace satyrr::testing
