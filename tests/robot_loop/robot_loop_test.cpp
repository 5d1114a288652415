// RobotLoop: the loop order, what the core sees (time, device clock, command, link, e-stop)
// and the lock-step time base, on fake devices and a recording core.
#include "satyrr/robot/loop/robot_loop.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "satyrr/robot/control/robot_model.hpp"
#include "satyrr/robot/sim/simulated_robot.hpp"

namespace satyrr::robot {
namespace {

using Events = std::vector<std::string>;

// Motors that log each cycle, keep the commands they were sent and number their replies.
class FakeMotors final : public MotorSet {
 public:
  explicit FakeMotors(Events& e) : events_(e) {}
  void enable() override {}
  void disable() noexcept override {}
  DeviceStatus cycle(const MotorSetCommand& command, std::int64_t now_mono_ns,
                     MotorSetReading& reading) noexcept override {
    events_.push_back("cycle");
    sent.push_back(command);
    cycle_now.push_back(now_mono_ns);
    reading.motors[0].position_rad = static_cast<double>(sent.size());
    return status;
  }
  std::vector<MotorSetCommand> sent;
  std::vector<std::int64_t> cycle_now;
  DeviceStatus status = DeviceStatus::kOk;

 private:
  Events& events_;
};

class FakeImu final : public Imu {
 public:
  explicit FakeImu(Events& e) : events_(e) {}
  DeviceStatus poll(std::int64_t now_mono_ns, ImuSample& latest) noexcept override {
    events_.push_back("poll");
    latest.sample_stamp_mono_ns = now_mono_ns;
    ++latest.sample_count;
    return DeviceStatus::kDegraded;
  }

 private:
  Events& events_;
};

// Devices whose clock runs kDeviceOffsetNs ahead of the robot computer's.
class FakeDevices final : public LoopDevices {
 public:
  static constexpr std::int64_t kDeviceOffsetNs = 7;
  FakeDevices() : motors_(events), imu_(events) {}
  MotorSet& motors() override { return motors_; }
  Imu& imu() override { return imu_; }
  std::int64_t device_now_mono_ns(std::int64_t now_mono_ns) const noexcept override {
    return now_mono_ns + kDeviceOffsetNs;
  }
  void tick(std::int64_t period_ns, std::int64_t now_mono_ns) noexcept override {
    events.push_back("tick");
    ticks.push_back({period_ns, now_mono_ns});
  }
  FakeMotors& fake_motors() { return motors_; }

  Events events;
  std::vector<std::pair<std::int64_t, std::int64_t>> ticks;

 private:
  FakeMotors motors_;
  FakeImu imu_;
};

// Keeps what it saw; step k commands a wheel torque of 100 + k.
class RecordingCore {
 public:
  explicit RecordingCore(Events& e) : events_(e) {}
  void step(const RobotStepInput& in, RobotStepOutput& out) noexcept {
    events_.push_back("core");
    seen.push_back(in);
    out.motors.motors[0].torque_ff_nm = 100.0 + static_cast<double>(seen.size() - 1);
  }
  std::vector<RobotStepInput> seen;

 private:
  Events& events_;
};

constexpr LoopPeriod kPeriod{1'200'480, 1'200'480 * 1e-9};

struct LoopRig {
  FakeDevices devices;
  RobotLoop<RecordingCore> loop{devices, kPeriod, devices.events};
  const RobotStepInput& seen(std::size_t k) { return loop.core().seen.at(k); }
};

TEST(RobotLoop, when_stepped_expect_devices_read_then_inputs_then_core_then_tick) {
  LoopRig r;
  for (int k = 0; k < 2; ++k) {
    r.loop.step(1000, 2000,
                [&](RobotLoopInputs&) noexcept { r.devices.events.push_back("inputs"); });
  }
  const Events expected{"cycle", "poll", "inputs", "core", "tick",
                        "cycle", "poll", "inputs", "core", "tick"};
  EXPECT_EQ(r.devices.events, expected);
}

TEST(RobotLoop, when_core_computes_a_command_expect_motors_receive_it_in_the_next_step) {
  LoopRig r;
  for (int k = 0; k < 4; ++k) r.loop.step(1000 + k, 1000 + k);
  const auto& sent = r.devices.fake_motors().sent;
  ASSERT_EQ(sent.size(), 4U);
  EXPECT_EQ(sent[0].motors[0].torque_ff_nm, 0.0) << "the first cycle sends the zero command";
  for (std::size_t k = 1; k < sent.size(); ++k) {
    EXPECT_EQ(sent[k].motors[0].torque_ff_nm, 100.0 + static_cast<double>(k - 1)) << "step " << k;
  }
  EXPECT_EQ(r.loop.output().motors.motors[0].torque_ff_nm, 103.0)
      << "the last step's command waits for the next cycle";
}

TEST(RobotLoop, when_stepped_expect_core_sees_this_steps_readings_and_device_status) {
  LoopRig r;
  r.devices.fake_motors().status = DeviceStatus::kFault;
  r.loop.step(5000, 5000);
  r.loop.step(6000, 6000);
  EXPECT_EQ(r.seen(0).motors.motors[0].position_rad, 1.0);
  EXPECT_EQ(r.seen(1).motors.motors[0].position_rad, 2.0);
  EXPECT_EQ(r.seen(1).imu.sample_count, 2U);
  EXPECT_EQ(r.loop.motors_status(), DeviceStatus::kFault);
  EXPECT_EQ(r.loop.imu_status(), DeviceStatus::kDegraded);
}

TEST(RobotLoop, when_stepped_expect_given_time_device_clock_period_dt_and_tick_to_given_time) {
  LoopRig r;
  r.loop.step(10'000, 12'345);
  const RobotStepInput& in = r.seen(0);
  EXPECT_EQ(in.now_mono_ns, 10'000);
  EXPECT_EQ(in.device_now_mono_ns, 10'000 + FakeDevices::kDeviceOffsetNs);
  EXPECT_EQ(r.devices.fake_motors().cycle_now.at(0), 10'000 + FakeDevices::kDeviceOffsetNs)
      << "devices on their clock";
  EXPECT_EQ(in.imu.sample_stamp_mono_ns, 10'000 + FakeDevices::kDeviceOffsetNs);
  EXPECT_EQ(in.dt_s, kPeriod.dt_s);
  ASSERT_EQ(r.devices.ticks.size(), 1U);
  EXPECT_EQ(r.devices.ticks[0].first, kPeriod.period_ns);
  EXPECT_EQ(r.devices.ticks[0].second, 12'345);
  EXPECT_EQ(r.loop.steps(), 1U);
}

TEST(RobotLoop, when_command_present_expect_core_sees_newest_sample_and_none_before) {
  LoopRig r;
  r.loop.step(1, 1);
  EXPECT_FALSE(r.seen(0).command_present);
  CommandSample c;
  c.session_id = 42;
  c.seq = 9;
  c.receive_mono_ns = 77;
  c.setpoint.mode = TeleopMode::kVelocity;
  c.setpoint.forward_velocity_mps = 0.5;
  r.loop.step(2, 2, [&](RobotLoopInputs& in) noexcept {
    in.command_present = true;
    in.command = c;
  });
  const RobotStepInput& in = r.seen(1);
  ASSERT_TRUE(in.command_present);
  EXPECT_EQ(in.command.session_id, 42U);
  EXPECT_EQ(in.command.seq, 9U);
  EXPECT_EQ(in.command.receive_mono_ns, 77);
  EXPECT_EQ(in.command.setpoint.mode, TeleopMode::kVelocity);
  EXPECT_EQ(in.command.setpoint.forward_velocity_mps, 0.5);
  r.loop.step(3, 3);
  EXPECT_TRUE(r.seen(2).command_present) << "inputs persist between steps";
  EXPECT_EQ(r.seen(2).command.seq, 9U);
}

link::LinkSnapshot snapshot(std::uint64_t received, std::uint64_t lost) {
  link::LinkSnapshot s;
  s.rx.received = received;
  s.rx.lost = lost;
  s.rx.loss_percent_window = 12.5;
  return s;
}

TEST(RobotLoopLink, when_fewer_than_50_commands_seen_expect_loss_invalid_and_from_50_valid) {
  EXPECT_FALSE(link_input(snapshot(0, 0)).loss_valid);
  EXPECT_FALSE(link_input(snapshot(40, 9)).loss_valid);
  EXPECT_TRUE(link_input(snapshot(40, 10)).loss_valid);
  EXPECT_TRUE(link_input(snapshot(50, 0)).loss_valid);
  EXPECT_EQ(link_input(snapshot(40, 10)).loss_percent_window, 12.5);
  EXPECT_EQ(link_input(snapshot(1, 0)).loss_percent_window, 12.5)
      << "the value passes, its validity is separate";
}

TEST(RobotLoopLink, when_one_way_latency_known_expect_its_p99_and_validity) {
  link::LinkSnapshot s;
  EXPECT_FALSE(link_input(s).latency_valid);
  s.rx.one_way.valid = true;
  s.rx.one_way.p99_ms = 3.25;
  s.rx.one_way.p50_ms = 1.0;
  s.rtt.valid = true;
  s.rtt.p99_ms = 99.0;
  const safety::LinkInput l = link_input(s);
  EXPECT_TRUE(l.latency_valid);
  EXPECT_EQ(l.latency_p99_ms, 3.25);
}

TEST(RobotLoopLink, when_stepped_with_a_snapshot_expect_core_sees_its_link_input) {
  LoopRig r;
  r.loop.step(1, 1, [](RobotLoopInputs& in) noexcept {
    in.link = snapshot(60, 2);
    in.link.rx.one_way.valid = true;
    in.link.rx.one_way.p99_ms = 8.0;
  });
  const safety::LinkInput& l = r.seen(0).link;
  EXPECT_TRUE(l.loss_valid);
  EXPECT_EQ(l.loss_percent_window, 12.5);
  EXPECT_TRUE(l.latency_valid);
  EXPECT_EQ(l.latency_p99_ms, 8.0);
}

TEST(RobotLoopEstop, when_no_operator_sample_expect_no_hmi_estop_and_local_inputs_passed) {
  LoopRig r;
  r.loop.step(1, 1, [](RobotLoopInputs& in) noexcept {
    in.local_estop = true;
    in.local_reset = true;
  });
  const safety::EstopInput& e = r.seen(0).estop;
  EXPECT_FALSE(e.hmi_estop);
  EXPECT_FALSE(e.hmi_reset);
  EXPECT_EQ(e.ended_session_id, 0U);
  EXPECT_TRUE(e.local_estop);
  EXPECT_TRUE(e.local_reset);
}

TEST(RobotLoopEstop, when_the_edge_counts_a_new_assertion_or_reset_expect_one_request_each) {
  EstopMapping m;
  RobotLoopInputs in;
  safety::SafetyOutput last;
  safety::EstopLatch& latch = last.latch;
  std::int64_t now = 1'000'000'000;
  in.estop_assertions = 1;
  in.estop_assertion.session_id = 0xA;
  in.estop_assertion.estop = true;
  in.estop_assertion.receive_mono_ns = now;
  EXPECT_TRUE(m.update(in, last, now).hmi_estop);
  latch.hmi = true;  // the supervisor latched it
  EXPECT_FALSE(m.update(in, last, now += 1'000'000).hmi_estop)
      << "the same count is no new assertion";
  in.reset_requests = 1;
  in.reset_request.session_id = 0xA;  // the latching session
  EXPECT_TRUE(m.update(in, last, now += 1'000'000).hmi_reset);
  EXPECT_FALSE(m.update(in, last, now += 1'000'000).hmi_reset)
      << "the same count is no new request";
  in.reset_requests = 2;
  in.reset_request.session_id = 0xB;  // another session, the owner alive
  EXPECT_FALSE(m.update(in, last, now += 1'000'000).hmi_reset);
  EXPECT_EQ(m.authority().refused_resets(), 1U);
}

TEST(
    RobotLoopEstop,
    when_the_controller_says_its_session_ended_expect_ended_session_id_until_a_sample_says_otherwise) {
  EstopMapping m;
  RobotLoopInputs in;
  safety::SafetyOutput last;
  last.control.session_id = 0xABCD;  // it holds control
  in.operator_present = true;
  in.operator_sample.session_id = 0xABCD;
  EXPECT_EQ(m.update(in, last, 1).ended_session_id, 0U);
  in.operator_sample.session_ended = true;
  EXPECT_EQ(m.update(in, last, 2).ended_session_id, 0xABCDU);
  EXPECT_EQ(m.update(in, last, 3).ended_session_id, 0xABCDU);
  in.operator_sample.session_ended = false;
  EXPECT_EQ(m.update(in, last, 4).ended_session_id, 0U);
}

TEST(
    RobotLoopOperator,
    when_enable_count_changes_within_a_session_expect_one_enable_and_a_first_sample_never_enables) {
  OperatorMapping m;
  RobotLoopInputs in;
  EXPECT_FALSE(m.update(in).enable);
  in.operator_present = true;
  in.operator_sample.session_id = 0xA;
  in.operator_sample.enable_count = 5;  // the durable sample a restarted robot reads first
  EXPECT_FALSE(m.update(in).enable) << "the first sample of a session is the baseline";
  EXPECT_FALSE(m.update(in).enable);
  in.operator_sample.enable_count = 6;
  EXPECT_TRUE(m.update(in).enable);
  EXPECT_FALSE(m.update(in).enable) << "one enable per change";
  in.operator_sample.session_id = 0xB;  // a new or restarted HMI
  in.operator_sample.enable_count = 9;
  EXPECT_FALSE(m.update(in).enable) << "a new session's first sample never enables";
  in.operator_sample.enable_count = 10;
  EXPECT_TRUE(m.update(in).enable);
}

TEST(RobotLoopOperator, when_a_checkin_arrives_expect_its_session_and_arrival_passed_to_the_core) {
  LoopRig r;
  r.loop.step(1, 1);
  EXPECT_FALSE(r.seen(0).op.checkin_present);
  r.loop.step(2, 2, [](RobotLoopInputs& in) noexcept {
    in.checkin_present = true;
    in.checkin = {0xC0FFEE, 12345};
    in.latch_save_failed = true;
  });
  EXPECT_TRUE(r.seen(1).op.checkin_present);
  EXPECT_EQ(r.seen(1).op.checkin_session_id, 0xC0FFEEU);
  EXPECT_EQ(r.seen(1).op.checkin_rx_mono_ns, 12345);
  EXPECT_TRUE(r.seen(1).store.latch_save_failed);
}

TEST(RobotLoopPeriod, when_from_rate_expect_rounded_ns_and_dt_from_the_ns) {
  const LoopPeriod p = loop_period_from_rate(833.0);
  EXPECT_EQ(p.period_ns, 1'200'480);
  EXPECT_EQ(p.dt_s, 1'200'480 * 1e-9);
}

TEST(RobotLoopPeriod, when_from_seconds_expect_dt_exact_and_rounded_ns) {
  const LoopPeriod p = loop_period_from_seconds(1.0 / 833.0);
  EXPECT_EQ(p.dt_s, 1.0 / 833.0);
  EXPECT_EQ(p.period_ns, 1'200'480);
}

TEST(RobotLoopLockStep,
     when_run_on_simulated_robot_expect_plant_time_advances_by_the_period_each_step) {
  constexpr std::int64_t kOrigin = 5'000'000'000;
  sim::SimulatedRobot sim(sim::default_sim_config(control::RobotModel{}), kOrigin);
  Events events;
  RobotLoop<RecordingCore> loop(sim, loop_period_from_rate(833.0), events);
  sim.motors().enable();
  for (int k = 0; k < 100; ++k) {
    // Real-time clocks that jump about: lock-step ignores them.
    const std::int64_t wall = 1'000 + 37 * k * k;
    loop.step(wall, wall);
    EXPECT_EQ(loop.core().seen.back().device_now_mono_ns, kOrigin + k * loop.period().period_ns)
        << "step " << k;
    EXPECT_EQ(loop.core().seen.back().now_mono_ns, wall);
  }
  EXPECT_EQ(sim.now_mono_ns(), kOrigin + 100 * loop.period().period_ns);
  EXPECT_EQ(sim.plant().time_ns(), 100 * 1'200'480);
}

}  // namespace
}  // namespace satyrr::robot
