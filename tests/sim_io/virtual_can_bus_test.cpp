// VirtualCanBus and FrameLevelSimDevices pieces (label unit): simulated-time latency, no
// waiting, frame counts, drops, silent motors, the firmware timeout, the joint mapping.
#include <gtest/gtest.h>

#include "frame_level_loop.hpp"
#include "satyrr/robot_io/mini_cheetah_codec.hpp"

using namespace satyrr::test;
using satyrr::robot::Motor;
using satyrr::robot_io::CanFrame;
using satyrr::robot_io::CanIoStatus;

namespace {

class ManualClock final : public sio::SimClock {
 public:
  std::int64_t now_mono_ns() const noexcept override { return now; }
  std::int64_t now = 1'000'000'000;
};

struct BusRig {
  explicit BusRig(sio::SimBusConfig cfg = {})
      : io(deployed_configs().io), bus(joints, clock, io.motors, cfg) {}
  rio::RobotIoConfig io;
  rio::IndependentJoints joints;
  ManualClock clock;
  sio::VirtualCanBus bus;
  CanFrame to(Motor m, rio::SpecialFrame kind) const {
    return rio::encode_special(io.motors.motors[satyrr::robot::index(m)].can_id, kind);
  }
};

}  // namespace

TEST(VirtualCanBus,
     when_reply_not_due_by_deadline_expect_timeout_at_once_then_reply_after_two_latencies) {
  sio::SimBusConfig cfg;
  cfg.latency_s = 0.0003;
  BusRig rig(cfg);
  ASSERT_EQ(rig.bus.send(rig.to(Motor::kHipRight, rio::SpecialFrame::kEnterMotorMode)),
            CanIoStatus::kOk);
  CanFrame in;
  const std::int64_t t0 = rig.clock.now;
  EXPECT_EQ(rig.bus.receive(in, t0 + 599'999), CanIoStatus::kTimeout)
      << "round trip is 600 us of simulated time";
  EXPECT_TRUE(rig.bus.firmware(Motor::kHipRight).motor_mode())
      << "the command itself arrived after 300 us";
  ASSERT_EQ(rig.bus.receive(in, t0 + 600'000), CanIoStatus::kOk);
  EXPECT_EQ(in.stamp_mono_ns, t0 + 600'000);
  EXPECT_EQ(in.id, rig.io.motors.master_id);
  EXPECT_EQ(in.data[0], rig.io.motors.motors[1].can_id);
  // Nothing in flight: a deadline an hour ahead returns at once (no sleeping, no wall clock).
  EXPECT_EQ(rig.bus.receive(in, t0 + 3'600'000'000'000LL), CanIoStatus::kTimeout);
  EXPECT_EQ(rig.bus.in_flight(), 0U);
}

TEST(VirtualCanBus, when_frames_dropped_expect_counted_per_direction_and_reproducible_by_seed) {
  sio::SimBusConfig cfg;
  cfg.drop_probability = 0.3;
  cfg.seed = 42;
  auto run = [&] {
    BusRig rig(cfg);
    std::uint64_t got = 0;
    for (int k = 0; k < 1000; ++k) {
      rig.bus.send(rig.to(Motor::kWheelLeft, rio::SpecialFrame::kEnterMotorMode));
      CanFrame in;
      while (rig.bus.receive(in, rig.clock.now + 1'000'000) == CanIoStatus::kOk) ++got;
      rig.clock.now += 1'000'000;
    }
    const auto s = rig.bus.stats().motors[satyrr::robot::index(Motor::kWheelLeft)];
    EXPECT_EQ(s.commands_sent, 1000U);
    EXPECT_EQ(got, s.replies_delivered);
    EXPECT_EQ(s.commands_sent - s.commands_dropped, s.replies_sent);
    EXPECT_EQ(s.replies_sent - s.replies_dropped, s.replies_delivered);
    EXPECT_NEAR(static_cast<double>(s.commands_dropped), 300.0, 60.0);
    EXPECT_NEAR(static_cast<double>(s.replies_dropped), 0.3 * static_cast<double>(s.replies_sent),
                60.0);
    return s.replies_delivered;
  };
  EXPECT_EQ(run(), run()) << "same seed, same drops";
}

TEST(VirtualCanBus, when_frame_addressed_to_no_motor_expect_counted_and_unanswered) {
  BusRig rig;
  rig.bus.send(rio::encode_special(0x55, rio::SpecialFrame::kEnterMotorMode));
  CanFrame in;
  EXPECT_EQ(rig.bus.receive(in, rig.clock.now + 10'000'000), CanIoStatus::kTimeout);
  EXPECT_EQ(rig.bus.stats().unaddressed_frames, 1U);
}

TEST(FrameLevelDevices, when_motor_goes_silent_expect_no_reply_fault_within_3_cycles) {
  const DeployedConfigs c = deployed_configs();
  ss::SimulatedRobot robot(c.sim);
  sio::FrameLevelSimDevices dev(c.io, sio::SimBusConfig{}, robot);
  dev.motors().enable();
  satyrr::robot::MotorSetCommand cmd{};
  satyrr::robot::MotorSetReading r{};
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(dev.motors().cycle(cmd, robot.now_mono_ns(), r), satyrr::robot::DeviceStatus::kOk);
    dev.tick(c.control.loop_period_s);
  }
  dev.bus().set_silent(Motor::kWheelRight, true);
  const auto w = satyrr::robot::index(Motor::kWheelRight);
  int fault_cycle = 0;
  for (int k = 1; k <= 3 && fault_cycle == 0; ++k) {
    dev.motors().cycle(cmd, robot.now_mono_ns(), r);
    if (r.motor_faults[w] & satyrr::robot::kMotorFaultNoReply) fault_cycle = k;
    dev.tick(c.control.loop_period_s);
  }
  EXPECT_GE(fault_cycle, 1) << "kMotorFaultNoReply must be raised within 3 cycles";
  EXPECT_EQ(r.missed_replies[w], static_cast<std::uint64_t>(fault_cycle));
  for (auto m : {Motor::kHipLeft, Motor::kHipRight, Motor::kWheelLeft}) {
    EXPECT_EQ(r.motor_faults[satyrr::robot::index(m)], 0U) << "only the silent motor is at fault";
  }
  EXPECT_EQ(dev.motors().cycle(cmd, robot.now_mono_ns(), r), satyrr::robot::DeviceStatus::kFault);
  EXPECT_GT(dev.bus().stats().motors[w].commands_unheard, 0U);
}

TEST(FrameLevelDevices, when_manager_stops_sending_expect_firmware_timeout_zeroes_plant_torque) {
  const DeployedConfigs c = deployed_configs();
  ss::SimulatedRobot robot(c.sim);
  sio::SimBusConfig bus;
  bus.firmware_timeout_s = 0.05;
  sio::FrameLevelSimDevices dev(c.io, bus, robot);
  dev.motors().enable();
  satyrr::robot::MotorSetCommand cmd{};
  for (auto& m : cmd.motors) m.torque_ff_nm = 1.5;  // joint side; the mapping flips some motors
  satyrr::robot::MotorSetReading r{};
  const double dt = c.control.loop_period_s;
  for (int k = 0; k < 20; ++k) {
    dev.motors().cycle(cmd, robot.now_mono_ns(), r);
    dev.tick(dt);
  }
  const std::int64_t last_cycle_ns = robot.now_mono_ns();
  auto torques = robot.plant().joint_states();
  for (std::size_t i = 0; i < 4; ++i) {
    // Through the codec (12-bit torque over +-18 N m) and both direction mappings.
    EXPECT_NEAR(torques[i].torque_nm, 1.5, 0.01)
        << "motor " << i << " applies its command while commanded";
  }
  // The motor manager goes quiet; the plant keeps running.
  while (robot.now_mono_ns() - last_cycle_ns < 40'000'000) dev.tick(dt);
  torques = robot.plant().joint_states();
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_NE(torques[i].torque_nm, 0.0) << "motor " << i << " before the timeout";
  while (robot.now_mono_ns() - last_cycle_ns < 55'000'000) dev.tick(dt);
  torques = robot.plant().joint_states();
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(torques[i].torque_nm, 0.0)
        << "motor " << i << ": the firmware timeout must make the joint limp";
    EXPECT_TRUE(dev.bus().firmware(static_cast<Motor>(i)).timed_out());
  }
}

TEST(FrameLevelDevices,
     when_channel_mapped_expect_joint_side_reading_equals_plant_within_codec_quantisation) {
  DeployedConfigs c = deployed_configs();
  c.io.motors.motors[0].offset_rad =
      0.3;  // hip_left: +1 with offset; hip_right: -1 (robot_io.yaml)
  c.sim.initial_pitch_rad = 0.05;
  ss::SimulatedRobot robot(c.sim);
  sio::FrameLevelSimDevices dev(c.io, sio::SimBusConfig{}, robot);
  dev.motors().enable();
  satyrr::robot::MotorSetCommand cmd{};
  satyrr::robot::MotorSetReading r{};
  for (int k = 0; k < 100; ++k) {  // the robot falls over slowly: joints move
    dev.motors().cycle(cmd, robot.now_mono_ns(), r);
    dev.tick(c.control.loop_period_s);
  }
  dev.motors().cycle(cmd, robot.now_mono_ns(), r);
  const auto truth = robot.plant().joint_states();
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& rg = c.io.motors.motors[i].ranges;
    const double p_step = 2 * rg.position_max_rad / 65535.0;   // 16 bit
    const double v_step = 2 * rg.velocity_max_radps / 4095.0;  // 12 bit
    EXPECT_NEAR(r.motors[i].position_rad, truth[i].position_rad, p_step) << "motor " << i;
    EXPECT_NEAR(r.motors[i].velocity_radps, truth[i].velocity_radps, v_step) << "motor " << i;
    EXPECT_TRUE(r.motors[i].fresh);
  }
  EXPECT_GT(std::abs(truth[2].velocity_radps), 0.05)
      << "the wheels must be moving for the check to mean anything";
}

TEST(FrameLevelDevices, when_round_trip_exceeds_reply_deadline_expect_setup_refusal) {
  const DeployedConfigs c = deployed_configs();
  ss::SimulatedRobot robot(c.sim);
  sio::SimBusConfig bus;
  bus.latency_s = 0.0005;  // 1 ms round trip vs the 0.8 ms deadline
  EXPECT_THROW(sio::FrameLevelSimDevices(c.io, bus, robot), std::invalid_argument);
}
