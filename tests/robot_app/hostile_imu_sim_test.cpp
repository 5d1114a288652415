// A VN-100 that keeps sending CRC-valid packets with impossible contents, on the robot
// agent's own step (RobotLoop over RobotCore: safety supervisor + balance controller) with
// the simulated plant in lock-step. The IMU is the packet-level simulated VN-100: every
// sample becomes a real binary packet (valid CRC) through the real parser and
// accept_vn100_packet. A source between the plant's IMU and the packet encoder turns
// hostile at a set time: NaN pitch, an absurd pitch rate, or a TimeStartup that stops.
// Each must reach the supervisor as an IMU fault through the sample-age path (FAULTED,
// "IMU stale", the IMU fault bit), and the controller must never see the bad value.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "robot_config.hpp"
#include "satyrr/robot/core/robot_core.hpp"
#include "satyrr/robot/loop/robot_loop.hpp"
#include "satyrr/robot/sim/simulated_robot.hpp"
#include "satyrr/robot_sim_io/sim_vn100_imu.hpp"

namespace satyrr::robot::testing {
namespace {

using safety::SafetyReason;
using safety::SafetyState;

enum class Hostility { kNone, kNanPitch, kHugeRate, kFrozenTime };

// The plant's IMU, hostile from `from_ns` on (new samples keep coming, so packets keep coming).
class HostileImu final : public Imu {
 public:
  HostileImu(Imu& plant_imu, Hostility h, std::int64_t from_ns)
      : imu_(plant_imu), h_(h), from_ns_(from_ns) {}
  DeviceStatus poll(std::int64_t now, ImuSample& s) noexcept override {
    const DeviceStatus st = imu_.poll(now, s);
    if (h_ == Hostility::kNone || s.sample_stamp_mono_ns < from_ns_) return st;
    if (frozen_stamp_ns_ < 0) frozen_stamp_ns_ = s.sample_stamp_mono_ns;
    switch (h_) {
      case Hostility::kNanPitch:
        s.pitch_rad = std::numeric_limits<double>::quiet_NaN();
        break;
      case Hostility::kHugeRate:
        s.pitch_rate_radps = 1.0e6;
        break;
      case Hostility::kFrozenTime:
        s.sample_stamp_mono_ns = frozen_stamp_ns_;
        break;
      case Hostility::kNone:
        break;
    }
    return st;
  }

 private:
  Imu& imu_;
  Hostility h_;
  std::int64_t from_ns_;
  std::int64_t frozen_stamp_ns_ = -1;
};

class HostileImuDevices final : public LoopDevices {
 public:
  HostileImuDevices(const RobotAgentConfig& c, Hostility h, std::int64_t from_ns)
      : sim_(c.sim, 0),
        hostile_(sim_.imu(), h, from_ns),
        vn100_(hostile_, c.io.imu, c.sim_bus.imu, 7) {}
  MotorSet& motors() override { return sim_.motors(); }
  Imu& imu() override { return vn100_; }
  std::int64_t device_now_mono_ns(std::int64_t) const noexcept override {
    return sim_.now_mono_ns();
  }
  void tick(std::int64_t period_ns, std::int64_t) noexcept override { sim_.tick_ns(period_ns); }
  const sim::SimulatedRobot& sim() const { return sim_; }
  const robot_sim_io::SimVn100Imu& vn100() const { return vn100_; }

 private:
  sim::SimulatedRobot sim_;
  HostileImu hostile_;
  robot_sim_io::SimVn100Imu vn100_;
};

struct Outcome {
  SafetyState state_before = SafetyState::kIdle;
  SafetyState state_after = SafetyState::kIdle;
  SafetyReason reason_after = SafetyReason::kNone;
  std::uint32_t flags_after = 0;
  double fault_after_s = -1.0;  // from the hostile start to FAULTED
  bool controller_saw_non_finite = false;
  robot_io::Vn100SampleCheckStats check;
};

Outcome run(Hostility h) {
  const RobotAgentConfig c = load_robot_agent_config(SATYRR_ROBOT_YAML);
  constexpr std::int64_t kHostileFromNs = 2'000'000'000;
  HostileImuDevices dev(c, h, kHostileFromNs);
  RobotLoop<core::RobotCore> loop(dev, loop_period_from_rate(c.base.loop.rate_hz), c.control,
                                  c.safety, safety::EstopLatch{}, false);
  dev.motors().enable();
  Outcome o;
  const auto steps = static_cast<int>(2.5 * c.base.loop.rate_hz);
  for (int k = 0; k < steps; ++k) {
    const std::int64_t now = dev.sim().now_mono_ns();
    loop.step(now, now);
    const auto& out = loop.output();
    if (!std::isfinite(out.control.estimate.pitch_rad) ||
        !std::isfinite(out.control.estimate.pitch_rate_radps) ||
        std::abs(out.control.estimate.pitch_rate_radps) > 1e3) {
      o.controller_saw_non_finite = true;
    }
    if (now < kHostileFromNs) o.state_before = out.safety.state;
    if (now >= kHostileFromNs && o.fault_after_s < 0.0 &&
        out.safety.state == SafetyState::kFaulted) {
      o.fault_after_s = static_cast<double>(now - kHostileFromNs) * 1e-9;
    }
  }
  o.state_after = loop.output().safety.state;
  o.reason_after = loop.output().safety.reason;
  o.flags_after = loop.output().safety.fault_flags;
  o.check = dev.vn100().sample_check_stats();
  std::printf(
      "[ figure   ] hostility %d: FAULTED %.4f s after it began; packets refused: %llu non-finite, "
      "%llu out of range, %llu frozen clock; accepted %llu\n",
      static_cast<int>(h), o.fault_after_s, static_cast<unsigned long long>(o.check.non_finite),
      static_cast<unsigned long long>(o.check.out_of_range),
      static_cast<unsigned long long>(o.check.frozen_time),
      static_cast<unsigned long long>(o.check.accepted));
  return o;
}

}  // namespace

TEST(HostileImuSim, when_imu_is_sane_expect_balancing_throughout_as_the_control) {
  const Outcome o = run(Hostility::kNone);
  EXPECT_EQ(o.state_before, SafetyState::kBalancing);
  EXPECT_EQ(o.state_after, SafetyState::kBalancing) << safety::to_string(o.reason_after);
  EXPECT_EQ(o.check.non_finite + o.check.out_of_range + o.check.frozen_time, 0U);
  EXPECT_GT(o.check.accepted, 400U);
}

TEST(HostileImuSim,
     when_crc_valid_packets_carry_nan_pitch_expect_imu_fault_and_controller_never_sees_nan) {
  const RobotAgentConfig c = load_robot_agent_config(SATYRR_ROBOT_YAML);
  const Outcome o = run(Hostility::kNanPitch);
  EXPECT_EQ(o.state_before, SafetyState::kBalancing);
  EXPECT_EQ(o.state_after, SafetyState::kFaulted);
  EXPECT_EQ(o.reason_after, SafetyReason::kImuStale) << safety::to_string(o.reason_after);
  EXPECT_NE(o.flags_after & safety::kFaultImuStale, 0U);
  EXPECT_FALSE(o.controller_saw_non_finite);
  EXPECT_GT(o.check.non_finite, 50U);
  // Faulted once the last good sample is older than the supervisor's imu_stale_s.
  EXPECT_GT(o.fault_after_s, c.safety.imu_stale_s - 0.01);
  EXPECT_LT(o.fault_after_s, c.safety.imu_stale_s + 0.02);
}

TEST(HostileImuSim, when_crc_valid_packets_carry_an_absurd_rate_expect_imu_fault) {
  const RobotAgentConfig c = load_robot_agent_config(SATYRR_ROBOT_YAML);
  const Outcome o = run(Hostility::kHugeRate);
  EXPECT_EQ(o.state_after, SafetyState::kFaulted);
  EXPECT_EQ(o.reason_after, SafetyReason::kImuStale) << safety::to_string(o.reason_after);
  EXPECT_FALSE(o.controller_saw_non_finite);
  EXPECT_GT(o.check.out_of_range, 50U);
  EXPECT_LT(o.fault_after_s, c.safety.imu_stale_s + 0.02);
}

TEST(HostileImuSim,
     when_time_startup_freezes_expect_imu_fault_the_stale_time_after_the_clock_froze) {
  const RobotAgentConfig c = load_robot_agent_config(SATYRR_ROBOT_YAML);
  const Outcome o = run(Hostility::kFrozenTime);
  EXPECT_EQ(o.state_after, SafetyState::kFaulted);
  EXPECT_EQ(o.reason_after, SafetyReason::kImuStale) << safety::to_string(o.reason_after);
  EXPECT_NE(o.flags_after & safety::kFaultImuStale, 0U);
  EXPECT_GT(o.check.frozen_time, 50U);
  // The first N - 1 non-advancing packets still pass the check (N = frozen_time_after_samples),
  // but a sample's age counts from its own TimeStartup (SensorClockMap): they carry the
  // frozen time, so none of them looks fresh and the sample ages by imu_stale_s from the
  // moment the clock froze, not N - 1 packets later.
  EXPECT_GT(o.fault_after_s, c.safety.imu_stale_s - 0.01);
  EXPECT_LT(o.fault_after_s, c.safety.imu_stale_s + 0.02);
  const double read_time_stamping_s =
      (c.io.imu.frozen_time_after_samples - 1) / c.sim.imu_rate_hz + c.safety.imu_stale_s;
  EXPECT_LT(o.fault_after_s, read_time_stamping_s - 0.01)
      << "earlier than when each read refreshed the age";
}

}  // namespace satyrr::robot::testing
