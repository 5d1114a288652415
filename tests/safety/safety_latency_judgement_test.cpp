// The latency judgement end to end: a 1 kHz command stream with a chosen latency pattern
// goes through the robot's LinkMonitor (arrival side), and the SafetySupervisor is stepped
// at 833 Hz with the link input the robot loop gives it (robot::link_input, the agent's own
// mapping of the link snapshot). The link and safety sections come from the shipped robot
// config (deploy/config/robot.yaml).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "satyrr/common/config_reader.hpp"
#include "satyrr/common/teleop_setpoint.hpp"
#include "satyrr/link/link_monitor.hpp"
#include "satyrr/link/link_monitor_config.hpp"
#include "satyrr/link/link_monitor_config_yaml.hpp"
#include "satyrr/robot/loop/robot_loop.hpp"
#include "satyrr/robot/safety/safety_config.hpp"
#include "satyrr/robot/safety/safety_config_yaml.hpp"
#include "satyrr/robot/safety/safety_supervisor.hpp"

namespace satyrr::robot::safety {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kCommandPeriodNs = 1 * kMs;  // HMI, 1 kHz
constexpr std::int64_t kStepNs = 1'200'000;         // robot, 833 Hz
constexpr std::int64_t kT0 = 1'000'000 * kMs;       // arbitrary epoch of the stamps
constexpr std::uint64_t kSession = 0x5E55;
constexpr double kArmAtS = 0.6;  // the operator arms once the robot balances

struct Configs {
  link::LinkMonitorConfig link;
  SafetyConfig safety;
};

Configs robot_configs(const std::string& file) {
  auto top = config::ConfigSection::load_file(file);
  return {link::parse_link_monitor_config(top.section("link")),
          parse_safety_config(top.section("safety"))};
}

// One-way latency (ns) of the command sent at t_send_s; the stream is sent every 1 ms.
using LatencyOf = std::function<std::int64_t(double t_send_s, std::uint32_t seq)>;

struct Outcome {
  double first_degraded_s = -1.0;  // since the start; -1: never
  double first_safe_stop_s = -1.0;
  bool reached_teleoperated = false;
};

// Runs `duration_s` of stream and loop; the clocks are synchronised (one-way = stamps).
Outcome run(const Configs& c, double duration_s, const LatencyOf& latency) {
  link::LinkMonitor monitor(c.link, link::LinkSide::kRobot, 0);
  SafetySupervisor sup(c.safety);
  SafetyInput in;
  in.devices.imu_age_s = 0.002;
  in.controller.ready = true;
  in.command.setpoint.mode = TeleopMode::kVelocity;
  SafetyOutput out;
  Outcome o;

  // Arrivals in reception order (a stall delivers a burst at one instant, in order).
  struct Pending {
    std::int64_t rx_ns;
    std::uint32_t seq;
    std::int64_t tx_ns;
  };
  std::vector<Pending> arrivals;
  const auto n_cmd = static_cast<std::uint32_t>(duration_s * 1e9 / kCommandPeriodNs);
  for (std::uint32_t seq = 1; seq <= n_cmd; ++seq) {
    const std::int64_t tx = (seq - 1) * kCommandPeriodNs;
    arrivals.push_back({tx + latency(static_cast<double>(tx) * 1e-9, seq), seq, tx});
  }
  std::stable_sort(arrivals.begin(), arrivals.end(),
                   [](const Pending& a, const Pending& b) { return a.rx_ns < b.rx_ns; });

  std::size_t next = 0;
  std::int64_t last_rx_ns = -1;
  std::uint32_t last_seq = 0;
  double last_tx_s = 0.0;
  for (std::int64_t now = kStepNs; now < static_cast<std::int64_t>(duration_s * 1e9);
       now += kStepNs) {
    for (; next < arrivals.size() && arrivals[next].rx_ns <= now; ++next) {
      const Pending& p = arrivals[next];
      link::Arrival a;
      a.session_id = kSession;
      a.seq = p.seq;
      a.send_stamp_realtime_ns = kT0 + p.tx_ns;
      a.sample_stamp_realtime_ns = a.send_stamp_realtime_ns;
      a.receive_stamp_realtime_ns = kT0 + p.rx_ns;
      a.receive_mono_ns = p.rx_ns;
      monitor.rx().on_arrival(a);
      if (p.seq > last_seq) {
        last_seq = p.seq;
        last_rx_ns = p.rx_ns;
        last_tx_s = static_cast<double>(p.tx_ns) * 1e-9;
      }
    }
    // The robot agent's step: newest command, link snapshot -> supervisor.
    in.now_mono_ns = now;
    in.command.present = last_rx_ns >= 0;
    in.command.age_s = static_cast<double>(now - last_rx_ns) * 1e-9;
    in.command.session_id = kSession;
    in.command.seq = last_seq;
    in.command.setpoint.arm_request = last_tx_s >= kArmAtS && last_tx_s < kArmAtS + 0.2;
    // The HMI's e-stop check-in travels the same link: its newest arrival is the commands'.
    in.op.checkin_present = last_rx_ns >= 0;
    in.op.checkin_session_id = kSession;
    in.op.checkin_rx_mono_ns = last_rx_ns;
    in.link = robot::link_input(monitor.snapshot());
    sup.step(in, out);
    const double t_s = static_cast<double>(now) * 1e-9;
    if (out.state == SafetyState::kTeleoperated) o.reached_teleoperated = true;
    if (out.state == SafetyState::kDegraded && o.first_degraded_s < 0.0) o.first_degraded_s = t_s;
    if (out.state == SafetyState::kSafeStop && o.first_safe_stop_s < 0.0) o.first_safe_stop_s = t_s;
  }
  return o;
}

constexpr std::int64_t kBaseNs = 2 * kMs;  // a healthy link
constexpr double kFaultAtS = 3.0;

// From kFaultAtS on, every 50th command (2 %: the p99 lies among them) takes `slow_ns`.
LatencyOf two_percent_slow(std::int64_t slow_ns) {
  return [slow_ns](double t, std::uint32_t seq) {
    return t >= kFaultAtS && seq % 50 == 0 ? slow_ns : kBaseNs;
  };
}

// The receiver stalls for d_s at each of `starts`: what was sent meanwhile arrives at once
// when it wakes up (d, d - 1 ms, ... late).
LatencyOf stalls(std::vector<double> starts, double d_s) {
  return [starts, d_s](double t, std::uint32_t) {
    for (double s : starts) {
      if (t >= s && t < s + d_s) return static_cast<std::int64_t>((s + d_s - t) * 1e9) + kBaseNs;
    }
    return kBaseNs;
  };
}

class LatencyJudgement : public ::testing::Test {
 protected:
  Configs c = robot_configs(SATYRR_ROBOT_CONFIG);
};

TEST_F(LatencyJudgement, when_p99_just_below_threshold_for_10_s_expect_teleoperated_throughout) {
  const auto slow = static_cast<std::int64_t>((c.safety.degrade_latency_p99_ms - 1.0) * kMs);
  const Outcome o = run(c, 13.0, two_percent_slow(slow));
  EXPECT_TRUE(o.reached_teleoperated);
  EXPECT_LT(o.first_degraded_s, 0.0) << "degraded at " << o.first_degraded_s << " s";
  EXPECT_LT(o.first_safe_stop_s, 0.0);
}

TEST_F(LatencyJudgement, when_p99_just_above_threshold_sustained_expect_degraded_after_the_hold) {
  const auto slow = static_cast<std::int64_t>((c.safety.degrade_latency_p99_ms + 1.0) * kMs);
  const Outcome o = run(c, 10.0, two_percent_slow(slow));
  ASSERT_TRUE(o.reached_teleoperated);
  ASSERT_GT(o.first_degraded_s, 0.0) << "never degraded";
  // 2 % slow from the onset: the window p99 crosses once 1 % of the window is slow, i.e.
  // half a window later (+ one publish period); the hold starts there.
  EXPECT_GE(o.first_degraded_s, kFaultAtS + c.safety.degrade_latency_hold_s);
  EXPECT_LE(o.first_degraded_s, kFaultAtS + 0.5 * c.link.window_s + c.link.publish_period_s +
                                    c.safety.degrade_latency_hold_s + 0.1);
  EXPECT_LT(o.first_safe_stop_s, 0.0);
}

TEST_F(LatencyJudgement,
       when_a_small_fraction_is_very_late_expect_teleoperated_the_statistic_is_p99_not_max) {
  // 0.5 % of the commands 200 ms late: the max, not the p99.
  const Outcome o = run(c, 10.0, [](double t, std::uint32_t seq) {
    return t >= kFaultAtS && seq % 200 == 0 ? 200 * kMs : kBaseNs;
  });
  EXPECT_TRUE(o.reached_teleoperated);
  EXPECT_LT(o.first_degraded_s, 0.0) << "degraded at " << o.first_degraded_s << " s";
}

TEST_F(LatencyJudgement,
       when_the_receiver_stalls_once_just_below_command_stale_expect_teleoperated) {
  // 95 ms: the longest stall that does not safe-stop (newest command older than 0.1 s).
  const double d = c.safety.command_stale_s - 0.005;
  const Outcome o = run(c, 10.0, stalls({4.0}, d));
  EXPECT_TRUE(o.reached_teleoperated);
  EXPECT_LT(o.first_safe_stop_s, 0.0) << "the stall itself safe-stopped: the test proves nothing";
  EXPECT_LT(o.first_degraded_s, 0.0)
      << "one stall degraded the link at " << o.first_degraded_s << " s";
}

TEST_F(LatencyJudgement, when_the_receiver_stalls_every_half_second_expect_degraded) {
  std::vector<double> starts;
  for (double s = kFaultAtS; s < 10.0; s += 0.5) starts.push_back(s);
  const Outcome o = run(c, 10.0, stalls(starts, 0.09));
  ASSERT_TRUE(o.reached_teleoperated);
  EXPECT_GT(o.first_degraded_s, kFaultAtS + c.safety.degrade_latency_hold_s - 0.01)
      << "repeated stalls are a slow link";
  EXPECT_LT(o.first_degraded_s, kFaultAtS + c.safety.degrade_latency_hold_s + 0.5);
}

TEST_F(LatencyJudgement,
       when_the_first_commands_after_discovery_are_late_expect_armed_teleoperated_not_degraded) {
  // The robot is busy setting up for 150 ms: what was sent meanwhile arrives at once; it
  // arms at 0.6 s with those late samples still in its window.
  const Outcome o = run(c, 6.0, stalls({0.0}, 0.15));
  EXPECT_TRUE(o.reached_teleoperated);
  EXPECT_LT(o.first_degraded_s, 0.0) << "degraded at " << o.first_degraded_s << " s";
}

// The rule of SAFETY.md ("Latency judgement") in every robot config that ships or tests.
TEST(LatencyJudgementConfig,
     every_robot_config_holds_latency_longer_than_a_single_stall_lifts_the_window_p99) {
  for (const std::string file :
       {SATYRR_ROBOT_CONFIG, SATYRR_ROBOT_SIM_CONFIG, SATYRR_ROBOT_PACKAGED_CONFIG,
        SATYRR_ROBOT_FAULT_CONFIG, SATYRR_SAFETY_EXAMPLE_YAML}) {
    SCOPED_TRACE(file);
    const Configs c = robot_configs(file);  // the example has no link section: its defaults
    EXPECT_GT(c.safety.degrade_latency_hold_s,
              c.link.window_s + c.link.publish_period_s + c.safety.command_stale_s);
    EXPECT_GE(c.link.latency_min_samples, 100);
  }
}

}  // namespace
}  // namespace satyrr::robot::safety
