// Force feedback under injected delay (issue 19, label fault): both agents in their own
// network namespaces (the fault suite's harness), 50 +- 10 ms of delay on both directions
// (netem where the kernel has it, else the NFQUEUE fault_delayer), the simulated robot pushed
// with 10 N for 0.5 s every 3 s, the simulated pilot passive (the torso on the spring yields
// to the rendered force and commands the robot along the push: the case that pumps energy
// out of the channel), the feedback gain raised to 5.
// Run twice: the HMI's passivity port observing only (its observed energy goes negative),
// then controlling (observed energy >= 0 within the tolerance, forces < 100 N, no fall, and
// the rendered force still reaches at least half of the scaled disturbance, gain x 10 N).
// Needs root.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <memory>

#include "satyrr/testing/process.hpp"
#include "scenario_run.hpp"

namespace {

using namespace satyrr::fault;

constexpr double kGain = 5.0;
constexpr double kToleranceJ = 1e-6;  // the controller keeps W >= -tolerance (rounding only)

struct FeedbackRun {
  ScenarioResult r;
  double min_observed_j = 0.0, dissipated_j = 0.0, max_force_n = 0.0, max_scaled_n = 0.0;
  std::uint64_t dissipating_steps = 0;
  bool fell = true;
};

FeedbackRun run(const NetnsPair& pair, bool control, int domain) {
  const std::string dir = satyrr::testing::make_temp_dir("fault_ff");
  std::string d = satyrr::testing::read_file(SATYRR_DEPLOY_CONFIG_DIR "/hmi_devices.yaml");
  const auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = d.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) d.replace(at, from.size(), to);
  };
  replace("renderer: none", "renderer: direct");
  replace("gain: 1.0", "gain: " + std::to_string(kGain));
  replace("mode: control", control ? "mode: control" : "mode: observe");
  replace("pilot: active", "pilot: passive");
  satyrr::testing::write_file(dir + "/hmi_devices.yaml", d);

  Scenario s;
  s.name = control ? "ff_delay_50_control" : "ff_delay_50_observe";
  s.kind = FaultKind::kDelay;
  s.direction = Direction::kBoth;
  s.delay.delay_ms = 50.0;
  s.delay.jitter_ms = 10.0;
  s.run_s = 14.0;
  s.robot_args = {
      "--set", "devices.inject.push_n=10",           "--set", "devices.inject.push_after_s=5",
      "--set", "devices.inject.push_duration_s=0.5", "--set", "devices.inject.push_period_s=3"};
  s.hmi_args = {"--set", "input=devices",
                "--set", "devices_file=" + dir + "/hmi_devices.yaml",
                "--set", "pilot_file=" SATYRR_DEPLOY_CONFIG_DIR "/pilots/pilot_b.yaml",
                "--set", "goal.enabled=false"};
  RunEnv env{SATYRR_ROBOT_AGENT,      SATYRR_HMI_AGENT,     SATYRR_FAULT_DELAYER,
             SATYRR_FAULT_CONFIG_DIR, SATYRR_PROFILES_FILE, netem_available(pair)};
  FeedbackRun f;
  // 50 +- 10 ms can never make a command stale (0.1 s): a SAFE_STOP means the injection held
  // packets far longer than asked (the NFQUEUE delayer is a user-space program; measured here
  // once on a busy machine: one hold of 562 ms), so the premise failed: run once more, said so.
  for (int attempt = 0; attempt < 2; ++attempt) {
    f.r = run_scenario(s, domain, env, pair);
    bool stale = false;
    if (f.r.robot_summary && f.r.robot_summary["safety"]) {
      for (const auto& t : f.r.robot_summary["safety"]["transitions"]) {
        stale = stale || t["reason"].as<std::string>("") == "command stale";
      }
    }
    if (!stale) break;
    std::printf(
        "%s: attempt %d: the robot's command went stale (held beyond 0.1 s: the delay was not %.0f "
        "+- "
        "%.0f ms)%s\n",
        s.name.c_str(), attempt + 1, s.delay.delay_ms, s.delay.jitter_ms,
        attempt == 0 ? ": running it once more" : "");
  }
  EXPECT_EQ(f.r.robot_status, 0) << f.r.robot_stderr;
  EXPECT_EQ(f.r.hmi_status, 0) << f.r.hmi_stderr;
  const YAML::Node hf = f.r.hmi_summary["force_feedback"];
  const YAML::Node rb = f.r.robot_summary["balance"];
  if (!hf || !rb) {
    ADD_FAILURE() << "no summaries";
    return f;
  }
  f.min_observed_j = hf["min_observed_energy_j"].as<double>();
  f.dissipated_j = hf["dissipated_j"].as<double>();
  f.max_force_n = hf["max_abs_force_n"].as<double>();
  f.max_scaled_n = hf["max_abs_scaled_estimate_n"].as<double>();
  f.dissipating_steps = hf["dissipating_steps"].as<std::uint64_t>();
  f.fell = rb["fell"].as<bool>();
  std::printf(
      "%s (gain %.0f, delay 50+-10 ms both ways, %s): HMI port min observed energy %.4f J, "
      "dissipated %.4f J "
      "in %llu steps, E_in %.4f J, E_out %.4f J, robot E_in %.4f J; rendered max %.2f N of gain x "
      "estimate "
      "max %.2f N; fell %s; state-link one-way p50 %.1f ms\n",
      s.name.c_str(), kGain, f.r.mechanism.c_str(), f.min_observed_j, f.dissipated_j,
      static_cast<unsigned long long>(f.dissipating_steps), hf["energy_in_j"].as<double>(),
      hf["energy_out_j"].as<double>(), hf["robot_energy_in_j"].as<double>(), f.max_force_n,
      f.max_scaled_n, f.fell ? "yes" : "no", f.r.state.one_way_p50_ms);
  return f;
}

TEST(
    FaultForceFeedback,
    under_50ms_delay_the_passivity_controller_keeps_observed_energy_non_negative_and_the_force_useful) {
  if (geteuid() != 0) GTEST_SKIP() << "needs root (network namespaces, nftables, tc)";
  NetnsPair pair;
  const FeedbackRun observe = run(pair, false, 232);
  const FeedbackRun control = run(pair, true, 232);
  // Without the controller the delayed loop lets more energy out at the HMI port than came in
  // at the robot's: the observed energy goes negative.
  EXPECT_LT(observe.min_observed_j, -0.01)
      << "gain 5 with a yielding pilot was expected to break passivity";
  EXPECT_EQ(observe.dissipated_j, 0.0) << "observe only";
  // With it: W >= 0 within the tolerance, bounded forces, balanced, and the feedback useful.
  EXPECT_GE(control.min_observed_j, -kToleranceJ);
  EXPECT_GT(control.dissipated_j, 0.0) << "the controller acted";
  EXPECT_LT(control.max_force_n, 100.0);
  EXPECT_FALSE(control.fell);
  EXPECT_FALSE(observe.fell);
  // The scaled disturbance is gain x the 10 N push (the estimate's own peaks while the loop
  // moves the robot are larger, and beyond the actuators' 100 N anyway).
  EXPECT_GE(control.max_force_n, 0.5 * kGain * 10.0) << "a controller that zeroes the force fails";
  EXPECT_GT(control.max_scaled_n, 0.85 * kGain * 10.0) << "gain x the 10 N push reached the HMI";
}

}  // namespace
