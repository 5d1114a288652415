// HmiLoop without DDS: the operator side's link, arming and input policy, stepped in lock-step
// with the time the test gives.
#include "satyrr/hmi/loop/hmi_loop.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "hmi_test_config.hpp"
#include "satyrr/hmi_io/sim_hmi_device.hpp"
#include "satyrr/hmi_io/simulated_operator_device.hpp"

namespace satyrr::hmi {
namespace {

constexpr std::int64_t kStepNs = 1'000'000;
constexpr std::int64_t kT0 = 5'000'000'000;  // the loop's first step (any monotonic time)
constexpr std::int64_t kMs = 1'000'000;
constexpr std::uint32_t kBalancing = 1;  // RobotState SAFETY_STATE_* values
constexpr std::uint32_t kTeleoperated = 2;

// The robot as the DDS edge hands it to the loop: a new RobotState every step while `fresh`.
struct Robot {
  HmiLoopInput in;
  bool fresh = true;

  void waits_for_arm() {
    in.robot.safety_state = kBalancing;
    in.robot.driven = false;
    in.robot.waits_for_arm = true;
  }
  void driven() {
    in.robot.safety_state = kTeleoperated;
    in.robot.driven = true;
    in.robot.waits_for_arm = false;
  }
  const HmiLoopInput& at(std::int64_t now) {
    if (fresh) {
      in.robot.receive_mono_ns = now;
      ++in.robot_samples;
    }
    return in;
  }
};

// One 1 ms step: time advances, then the loop steps at it.
const HmiLoopOutput& tick(HmiLoop& loop, Robot& robot, std::int64_t& now) {
  now += kStepNs;
  return loop.step(now, robot.at(now));
}

HmiLoopConfig scripted_config() {
  HmiLoopConfig c;
  c.input = InputKind::kScripted;
  c.script.points = {{0.0, 0.0, 0.0}, {1.0, 0.5, 0.1}};  // ramp to 0.5 m/s, 0.1 rad/s in 1 s, hold
  return c;
}

HmiLoopConfig devices_config() {
  HmiLoopConfig c;
  c.input = InputKind::kDevices;
  c.core = shipped_hmi_config("pilot_b");
  return c;
}

std::unique_ptr<hmi_io::SimHmiDevice> standing_pilot(const HmiConfig& core) {
  return std::make_unique<hmi_io::SimHmiDevice>(core, hmi_sim::PilotBodyParams{},
                                                hmi_sim::PilotScript{}.then(0.0, 0.0), 1e-3);
}

// An HMI device whose samples are all invalid; remembers the last view it was given.
class FaultyDevice final : public hmi::HmiDevice {
 public:
  hmi::DeviceStatus read(HmiRawSample& s, std::int64_t now) noexcept override {
    s = HmiRawSample{};
    s.sample_stamp_mono_ns = now;
    return hmi::DeviceStatus::kFault;
  }
  hmi::DeviceStatus write(const std::array<double, 2>&, bool, std::int64_t) noexcept override {
    return hmi::DeviceStatus::kOk;
  }
  hmi::DeviceCounters counters() const noexcept override { return {}; }
  void observe(const OperatorView& v) noexcept override { view = v; }
  OperatorView view;
};

TEST(
    HmiLoop,
    when_no_robot_state_arrives_for_the_link_timeout_expect_a_stop_setpoint_with_reason_link_down) {
  HmiLoop loop(scripted_config(), nullptr, nullptr);
  Robot robot;
  robot.fresh = false;
  const HmiLoopOutput& first = loop.step(kT0, robot.at(kT0));  // nothing received yet
  EXPECT_FALSE(first.link_up);
  EXPECT_EQ(first.setpoint.mode, TeleopMode::kStop);
  EXPECT_EQ(first.stop_reason, StopReason::kLinkDown);

  robot.fresh = true;
  robot.driven();
  std::int64_t now = kT0;
  for (int k = 0; k < 2000; ++k) tick(loop, robot, now);
  const HmiLoopOutput& up = loop.output();
  ASSERT_TRUE(up.link_up);
  EXPECT_EQ(up.setpoint.mode, TeleopMode::kVelocity);
  EXPECT_DOUBLE_EQ(up.setpoint.forward_velocity_mps, 0.5);
  EXPECT_EQ(up.stop_reason, StopReason::kNone);

  robot.fresh = false;  // the last RobotState arrived at `now`
  const std::int64_t last_rx = now;
  while (now < last_rx + 499 * kMs) tick(loop, robot, now);
  EXPECT_TRUE(loop.output().link_up) << "0.499 s without a RobotState is within the 0.5 s timeout";
  EXPECT_DOUBLE_EQ(loop.output().setpoint.forward_velocity_mps, 0.5);
  now = last_rx + 499 * kMs;
  tick(loop, robot, now);
  const HmiLoopOutput& down = loop.output();
  EXPECT_FALSE(down.link_up);
  EXPECT_EQ(down.setpoint.mode, TeleopMode::kStop);
  EXPECT_EQ(down.setpoint.forward_velocity_mps, 0.0);
  EXPECT_EQ(down.setpoint.yaw_rate_radps, 0.0);
  EXPECT_EQ(down.setpoint.tilt_des_rad, 0.0);
  EXPECT_EQ(down.stop_reason, StopReason::kLinkDown);
}

TEST(
    HmiLoop,
    when_the_link_is_down_and_the_device_fails_expect_the_device_fault_as_stop_reason_and_no_driving_view) {
  FaultyDevice device;
  HmiLoop loop(devices_config(), &device, nullptr);
  Robot robot;
  robot.driven();
  loop.step(kT0, robot.at(kT0));
  EXPECT_TRUE(loop.output().link_up);
  EXPECT_TRUE(device.view.robot_driving);
  EXPECT_EQ(loop.output().stop_reason, StopReason::kDeviceFault);
  robot.fresh = false;
  loop.step(kT0 + 600 * kMs, robot.at(kT0 + 600 * kMs));
  EXPECT_FALSE(loop.output().link_up);
  EXPECT_FALSE(device.view.robot_driving)
      << "a robot behind a lost link is not driven, as far as the operator sees";
  EXPECT_EQ(loop.output().setpoint.mode, TeleopMode::kStop);
  EXPECT_EQ(loop.output().stop_reason, StopReason::kDeviceFault)
      << "the input's own reason comes first";
}

TEST(HmiLoop,
     when_the_operator_presses_arm_expect_arm_request_held_for_arm_pulse_s_from_the_press) {
  HmiLoopConfig c = scripted_config();
  c.op.arm_pulse_s = 0.2;
  HmiLoop loop(c, nullptr, nullptr);
  Robot robot;
  robot.waits_for_arm();
  std::int64_t now = kT0;
  for (int k = 0; k < 100; ++k) EXPECT_FALSE(tick(loop, robot, now).setpoint.arm_request);
  const std::int64_t press = now + kStepNs;
  robot.in.arm_press_mono_ns = press;
  int held = 0;
  for (int k = 0; k < 1000; ++k) {
    const bool arm = tick(loop, robot, now).setpoint.arm_request;
    EXPECT_EQ(arm, now < press + 200 * kMs)
        << "at " << (now - press) / kMs << " ms after the press";
    held += arm ? 1 : 0;
  }
  EXPECT_EQ(held, 200) << "1 kHz steps with arm_request set";
  robot.in.arm_press_mono_ns = now + kStepNs;  // a second press starts a new pulse
  EXPECT_TRUE(tick(loop, robot, now).setpoint.arm_request);
}

TEST(
    HmiLoop,
    when_auto_arm_and_the_robot_waits_expect_a_press_after_0_3s_repeated_every_second_until_driven) {
  HmiLoopConfig c = scripted_config();
  c.op.auto_arm = true;
  HmiLoop loop(c, nullptr, nullptr);
  Robot robot;
  robot.waits_for_arm();
  std::vector<std::int64_t> rising_ms;
  bool was = false;
  std::int64_t now = kT0;
  auto run_to = [&](std::int64_t end) {
    for (; now < end; now += kStepNs) {
      const bool arm = loop.step(now, robot.at(now)).setpoint.arm_request;
      if (arm && !was) rising_ms.push_back((now - kT0) / kMs);
      was = arm;
    }
  };
  run_to(kT0 + 3500 * kMs);
  EXPECT_EQ(rising_ms, (std::vector<std::int64_t>{300, 1300, 2300, 3300}));
  robot.driven();
  run_to(kT0 + 8000 * kMs);
  EXPECT_EQ(rising_ms.size(), 4U) << "no press while the robot is driven";

  HmiLoop manual(scripted_config(), nullptr, nullptr);  // auto_arm off: never
  Robot waiting;
  waiting.waits_for_arm();
  for (std::int64_t t = kT0; t < kT0 + 3000 * kMs; t += kStepNs) {
    ASSERT_FALSE(manual.step(t, waiting.at(t)).setpoint.arm_request);
  }
}

TEST(
    HmiLoop,
    when_scripted_expect_standing_still_until_the_robot_is_driven_then_the_profile_from_that_moment) {
  HmiLoop loop(scripted_config(), nullptr, nullptr);
  Robot robot;
  robot.waits_for_arm();
  std::int64_t now = kT0;
  for (int k = 0; k < 3000; ++k) {
    const HmiLoopOutput& o = tick(loop, robot, now);
    ASSERT_EQ(o.setpoint.mode, TeleopMode::kVelocity);
    ASSERT_EQ(o.setpoint.forward_velocity_mps, 0.0) << "the script waits for the robot";
    ASSERT_TRUE(o.scripted);
  }
  robot.driven();
  const std::int64_t driven_at = now + kStepNs;
  while (now < driven_at + 500 * kMs) tick(loop, robot, now);
  EXPECT_NEAR(loop.output().setpoint.forward_velocity_mps, 0.25, 1e-9) << "0.5 s into the profile";
  EXPECT_NEAR(loop.output().setpoint.yaw_rate_radps, 0.05, 1e-9);
  while (now < driven_at + 1500 * kMs) tick(loop, robot, now);
  EXPECT_DOUBLE_EQ(loop.output().setpoint.forward_velocity_mps, 0.5);
  robot.in.now_realtime_ns = 1'700'000'000'123'456'789;
  EXPECT_EQ(tick(loop, robot, now).sample_stamp_realtime_ns, robot.in.now_realtime_ns);
}

TEST(HmiLoop, when_the_link_is_down_expect_force_feedback_ignored_and_ramped_out) {
  HmiLoopConfig c = devices_config();
  c.core.force_feedback.renderer = ForceFeedbackConfig::Renderer::kDirect;
  auto device = standing_pilot(c.core);
  HmiLoop loop(c, device.get(), nullptr);
  Robot robot;
  robot.fresh = false;  // no robot at all: the link never comes up
  robot.in.force_feedback.present = true;
  robot.in.force_feedback.valid = true;
  robot.in.force_feedback.force_n[0] = 40.0;
  std::int64_t now = kT0;
  for (int k = 0; k < 1500; ++k) {
    robot.in.force_feedback.receive_stamp_mono_ns = now + kStepNs;
    ASSERT_EQ(tick(loop, robot, now).pipeline.feedback_ramp, 0.0) << "fresh feedback, no link";
  }
  robot.fresh = true;
  robot.waits_for_arm();
  for (int k = 0; k < 1000; ++k) {
    robot.in.force_feedback.receive_stamp_mono_ns = now + kStepNs;
    tick(loop, robot, now);
  }
  EXPECT_EQ(loop.output().pipeline.feedback_ramp, 0.0) << "link up, robot not driven: no feedback";
  robot.driven();
  for (int k = 0; k < 1000; ++k) {
    robot.in.force_feedback.receive_stamp_mono_ns = now + kStepNs;
    tick(loop, robot, now);
  }
  EXPECT_GT(loop.output().pipeline.feedback_ramp, 0.99)
      << "link up, robot driven: the feedback ramps in";
  robot.fresh = false;
  for (int k = 0; k < 1000; ++k) {
    robot.in.force_feedback.receive_stamp_mono_ns = now + kStepNs;  // still arriving, still fresh
    tick(loop, robot, now);
  }
  EXPECT_FALSE(loop.output().link_up);
  EXPECT_EQ(loop.output().pipeline.feedback_ramp, 0.0) << "link down 0.5 s + ramp out 0.3 s ago";
  EXPECT_GT(loop.output().pipeline.spring_ramp, 0.99) << "the local spring stays";
}

TEST(SimulatedOperatorDevice,
     when_the_robot_is_driven_short_of_the_mark_expect_the_pilot_to_lean_toward_it_else_stand) {
  HmiLoopConfig c = devices_config();
  hmi_sim::OperatorGoalConfig goal;
  goal.enabled = true;
  goal.distance_m = 4.0;
  hmi_io::SimulatedOperatorDevice device(standing_pilot(c.core), goal, c.core.pilot);
  HmiLoop loop(c, &device, nullptr);
  Robot robot;
  robot.in.robot.balance_valid = true;
  robot.waits_for_arm();
  std::int64_t now = kT0;
  for (int k = 0; k < 3000; ++k) tick(loop, robot, now);
  EXPECT_NEAR(loop.output().pipeline.p_x_input_m, 0.0, 0.01) << "waiting to be armed: upright";
  EXPECT_EQ(loop.output().setpoint.forward_velocity_mps, 0.0);
  robot.driven();
  for (int k = 0; k < 3000; ++k) tick(loop, robot, now);
  EXPECT_GT(loop.output().pipeline.p_x_input_m, 0.05) << "leaning toward the mark 4 m ahead";
  EXPECT_GT(loop.output().setpoint.forward_velocity_mps, 0.3);
  robot.in.robot.position_m = 4.0;  // arrived
  for (int k = 0; k < 3000; ++k) tick(loop, robot, now);
  EXPECT_NEAR(loop.output().pipeline.p_x_input_m, 0.0, 0.02) << "at the mark: upright again";
  EXPECT_EQ(loop.output().setpoint.forward_velocity_mps, 0.0);
  EXPECT_EQ(device.counters().received, 9000U) << "reads go to the wrapped simulated HMI";
}

TEST(HmiLoop, when_the_robot_announces_limits_below_the_command_expect_the_command_capped) {
  HmiLoop loop(scripted_config(), nullptr, nullptr);  // asks for 0.5 m/s, 0.1 rad/s
  Robot robot;
  robot.driven();
  robot.in.robot.top_speed_mps = 0.3;  // this robot's reference cap (RobotState, wire v2)
  robot.in.robot.max_yaw_rate_radps = 0.05;
  std::int64_t now = kT0;
  for (int k = 0; k < 2000; ++k) tick(loop, robot, now);
  EXPECT_DOUBLE_EQ(loop.output().setpoint.forward_velocity_mps, 0.3);
  EXPECT_DOUBLE_EQ(loop.output().setpoint.yaw_rate_radps, 0.05);
  EXPECT_TRUE(loop.output().capped_by_robot);
  // A robot above the command (the paper's 1.4 m/s) caps nothing.
  robot.in.robot.top_speed_mps = 1.4;
  robot.in.robot.max_yaw_rate_radps = 2.0;
  tick(loop, robot, now);
  EXPECT_DOUBLE_EQ(loop.output().setpoint.forward_velocity_mps, 0.5);
  EXPECT_FALSE(loop.output().capped_by_robot);
}

TEST(HmiLoop, when_the_robot_announces_no_limits_expect_the_command_unchanged) {
  bool capped = true;
  const TeleopSetpoint s{TeleopMode::kVelocity, -2.5, 3.0, 0.0, 0.0, 0.0, false};
  const TeleopSetpoint out = within_robot_limits(s, RobotStateSample{}, capped);
  EXPECT_DOUBLE_EQ(out.forward_velocity_mps, -2.5);
  EXPECT_DOUBLE_EQ(out.yaw_rate_radps, 3.0);
  EXPECT_FALSE(capped);
  RobotStateSample slow;
  slow.top_speed_mps = 1.0;
  EXPECT_DOUBLE_EQ(within_robot_limits(s, slow, capped).forward_velocity_mps, -1.0);
  EXPECT_TRUE(capped);
  // Acceleration mode commands a tilt: the robot's own tilt clamp judges it, not this.
  const TeleopSetpoint acc{TeleopMode::kAcceleration, 0.0, 0.0, 0.08, 0.0, 0.0, false};
  EXPECT_DOUBLE_EQ(within_robot_limits(acc, slow, capped).tilt_des_rad, 0.08);
  EXPECT_FALSE(capped);
}

TEST(HmiLoop, when_devices_input_lacks_a_device_expect_a_setup_error) {
  EXPECT_THROW(HmiLoop(devices_config(), nullptr, nullptr), std::invalid_argument);
  HmiLoopConfig joystick = devices_config();
  joystick.core.pilot.source = InputSource::kJoystick;
  auto device = standing_pilot(joystick.core);
  EXPECT_THROW(HmiLoop(joystick, device.get(), nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace satyrr::hmi
