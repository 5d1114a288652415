// The start-up window before the first IMU sample (issue 27 item 6): SAFETY.md counts an IMU
// with no sample yet as stale (FAULTED, "IMU stale"). On the robot agent's own step (RobotLoop
// over RobotCore: safety supervisor + balance controller) with the simulated plant in
// lock-step behind the packet-level simulated VN-100 (every sample a real binary packet
// through the real parser), its source held back until a set time (a VN-100 still booting, or
// a serial port that delivers nothing yet). Prints the state timeline from the first step:
// which state, for how long, before and after the first sample.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "robot_config.hpp"
#include "satyrr/robot/core/robot_core.hpp"
#include "satyrr/robot/loop/robot_loop.hpp"
#include "satyrr/robot/sim/simulated_robot.hpp"
#include "satyrr/robot_sim_io/sim_vn100_imu.hpp"

namespace satyrr::robot::testing {
namespace {

using safety::SafetyReason;
using safety::SafetyState;

// The plant's IMU, silent (no new sample) until `first_ns`.
class LateImu final : public Imu {
 public:
  LateImu(Imu& plant_imu, std::int64_t first_ns) : imu_(plant_imu), first_ns_(first_ns) {}
  DeviceStatus poll(std::int64_t now, ImuSample& s) noexcept override {
    if (now < first_ns_) return DeviceStatus::kOk;  // nothing arrived
    return imu_.poll(now, s);
  }

 private:
  Imu& imu_;
  std::int64_t first_ns_;
};

class LateImuDevices final : public LoopDevices {
 public:
  LateImuDevices(const RobotAgentConfig& c, std::int64_t first_ns)
      : sim_(c.sim, 0), late_(sim_.imu(), first_ns), vn100_(late_, c.io.imu, c.sim_bus.imu, 7) {}
  MotorSet& motors() override { return sim_.motors(); }
  Imu& imu() override { return vn100_; }
  std::int64_t device_now_mono_ns(std::int64_t) const noexcept override {
    return sim_.now_mono_ns();
  }
  void tick(std::int64_t period_ns, std::int64_t) noexcept override { sim_.tick_ns(period_ns); }
  const sim::SimulatedRobot& sim() const { return sim_; }

 private:
  sim::SimulatedRobot sim_;
  LateImu late_;
  robot_sim_io::SimVn100Imu vn100_;
};

struct Segment {
  SafetyState state;
  SafetyReason reason;
  double from_s;  // since the loop's first step (the step's time)
  bool damped;
};

struct Window {
  std::vector<Segment> segments;
  double first_sample_s = -1.0;  // the first step whose controller had an IMU sample
  bool imu_flag_first_step = false;
  std::uint64_t refused_enables = 0;
};

// Runs `seconds` from the loop's first step with the IMU's first sample due at `imu_first_s`.
Window run(double imu_first_s, double seconds, const std::vector<std::string>& overrides = {},
           double enable_at_s = -1.0) {
  const RobotAgentConfig c = load_robot_agent_config(SATYRR_ROBOT_YAML, overrides);
  LateImuDevices dev(c, static_cast<std::int64_t>(imu_first_s * 1e9));
  RobotLoop<core::RobotCore> loop(dev, loop_period_from_rate(c.base.loop.rate_hz), c.control,
                                  c.safety, safety::EstopLatch{}, false);
  dev.motors().enable();
  Window w;
  const std::int64_t t0 = dev.sim().now_mono_ns();
  const auto steps = static_cast<int>(seconds * c.base.loop.rate_hz);
  for (int k = 0; k < steps; ++k) {
    const std::int64_t now = dev.sim().now_mono_ns();
    const double t = static_cast<double>(now - t0) * 1e-9;
    loop.inputs().operator_present = enable_at_s >= 0.0;
    loop.inputs().operator_sample.session_id = 0xE;
    loop.inputs().operator_sample.enable_count = enable_at_s >= 0.0 && t >= enable_at_s ? 1 : 0;
    loop.step(now, now);
    const auto& out = loop.output();
    const bool damped = out.safety.motor_mode == safety::MotorMode::kDamped;
    if (k == 0) w.imu_flag_first_step = (out.safety.fault_flags & safety::kFaultImuStale) != 0;
    if (w.first_sample_s < 0.0 && out.control.estimate.valid) w.first_sample_s = t;
    if (w.segments.empty() || w.segments.back().state != out.safety.state)
      w.segments.push_back({out.safety.state, out.safety.reason, t, damped});
    w.refused_enables = out.safety.counters.refused_enables;
  }
  std::printf("[ figure   ] IMU's first sample due %.3f s, in the controller at %.4f s:",
              imu_first_s, w.first_sample_s);
  for (const Segment& s : w.segments)
    std::printf(" %.4f s %s (%s%s);", s.from_s, safety::to_string(s.state),
                safety::to_string(s.reason), s.damped ? ", damped" : "");
  std::printf(" refused enables %llu\n", static_cast<unsigned long long>(w.refused_enables));
  return w;
}

double entered(const Window& w, SafetyState s) {
  for (const Segment& seg : w.segments)
    if (seg.state == s) return seg.from_s;
  return -1.0;
}

TEST(StartupWindowSim,
     when_the_imu_sends_nothing_for_0_3_s_expect_faulted_imu_stale_until_the_clear_hold_after_it) {
  const RobotAgentConfig c = load_robot_agent_config(SATYRR_ROBOT_YAML);
  const Window w = run(0.3, 3.0);
  ASSERT_FALSE(w.segments.empty());
  EXPECT_EQ(w.segments.front().state, SafetyState::kFaulted)
      << "no IMU sample yet counts as stale (SAFETY.md), got "
      << safety::to_string(w.segments.front().state);
  EXPECT_EQ(w.segments.front().reason, SafetyReason::kImuStale)
      << safety::to_string(w.segments.front().reason);
  EXPECT_TRUE(w.segments.front().damped);
  EXPECT_TRUE(w.imu_flag_first_step) << "the IMU-stale fault bit in the first step";
  EXPECT_NEAR(w.first_sample_s, 0.3, 0.01);
  // The fault clears fault_clear_hold_s after the first sample, then IDLE -> BALANCING.
  const double idle_s = entered(w, SafetyState::kIdle);
  EXPECT_NEAR(idle_s, w.first_sample_s + c.safety.fault_clear_hold_s, 0.01);
  EXPECT_GT(entered(w, SafetyState::kBalancing), idle_s);
  for (const Segment& s : w.segments) {
    if (s.from_s < idle_s) {
      EXPECT_EQ(s.state, SafetyState::kFaulted) << "at " << s.from_s << " s";
    }
  }
}

TEST(StartupWindowSim, when_the_imu_streams_from_the_start_expect_never_faulted_and_balancing) {
  const Window w = run(0.0, 2.0);
  ASSERT_FALSE(w.segments.empty());
  for (const Segment& s : w.segments) {
    EXPECT_NE(s.state, SafetyState::kFaulted)
        << "at " << s.from_s << " s (" << safety::to_string(s.reason) << ")";
  }
  EXPECT_FALSE(w.imu_flag_first_step);
  EXPECT_GE(entered(w, SafetyState::kBalancing), 0.0);
  EXPECT_LT(entered(w, SafetyState::kBalancing), 0.1);
}

TEST(StartupWindowSim,
     when_the_operator_enables_before_the_imu_fault_clears_expect_refused_and_idle_waiting) {
  const RobotAgentConfig c = load_robot_agent_config(SATYRR_ROBOT_YAML);
  // The HMI's first sample (baseline) at once, its enable at 0.5 s: in the IMU's fault window.
  const Window w = run(0.3, 3.0, {"safety.balance_start=operator_enable"}, 0.5);
  EXPECT_EQ(w.segments.front().state, SafetyState::kFaulted);
  EXPECT_EQ(w.refused_enables, 1U) << "an enable while FAULTED is refused, not remembered";
  EXPECT_NEAR(entered(w, SafetyState::kIdle), w.first_sample_s + c.safety.fault_clear_hold_s, 0.01);
  EXPECT_LT(entered(w, SafetyState::kBalancing), 0.0) << "balancing without a new enable";
  EXPECT_EQ(w.segments.back().state, SafetyState::kIdle);
}

}  // namespace
}  // namespace satyrr::robot::testing
