#include <gtest/gtest.h>

#include "fake_can_bus.hpp"
#include "satyrr/robot_io/can_budget.hpp"
#include "satyrr/robot_io/mini_cheetah_motor_set.hpp"

using namespace satyrr::robot_io;
using satyrr::robot::DeviceStatus;
using satyrr::robot::Motor;
using satyrr::robot::MotorSetCommand;
using satyrr::robot::MotorSetReading;
using satyrr::robot_io::fakes::FakeCanBus;

namespace {

MotorManagerConfig config() {
  MotorManagerConfig c;
  const char* names[] = {"hip_left", "hip_right", "wheel_left", "wheel_right"};
  for (std::size_t i = 0; i < 4; ++i) {
    c.motors[i].name = names[i];
    c.motors[i].can_id = static_cast<std::uint32_t>(i + 1);
  }
  c.enable_reply_timeout_s = 0.001;
  return c;
}

std::uint8_t last_byte(const CanFrame& f) { return f.data[7]; }

struct Rig {
  FakeCanBus bus{{1, 2, 3, 4}};
  MiniCheetahMotorSet motors{bus, config()};
  MotorSetReading reading;
  DeviceStatus run(int cycles) {
    DeviceStatus s = DeviceStatus::kOk;
    for (int k = 0; k < cycles; ++k)
      s = motors.cycle(MotorSetCommand{}, 1'000'000 * (k + 1), reading);
    return s;
  }
};

}  // namespace

TEST(CanBudget, when_standard_frames_expect_textbook_bit_counts) {
  EXPECT_EQ(can_frame_bits(8, false), 111U);
  EXPECT_EQ(can_frame_bits(8, true), 135U);
  EXPECT_EQ(can_frame_bits(6, false), 95U);
  EXPECT_EQ(can_frame_bits(6, true), 115U);
  const CanBudget b = can_budget(4, 833.0, 1e6);
  EXPECT_EQ(b.bits_per_cycle, 1000U);
  EXPECT_NEAR(b.utilisation, 0.833, 1e-9);
}

TEST(CanBudget, when_rate_impossible_expect_refused_with_figures) {
  auto c = config();
  c.cycle_rate_hz = 1200.0;  // 1.0 ms of bus time in each 0.83 ms cycle
  c.reply_deadline_s = 0.0005;
  FakeCanBus bus{{1, 2, 3, 4}};
  try {
    MiniCheetahMotorSet m(bus, c);
    FAIL() << "expected the CAN budget check to refuse 4 motors at 1200 Hz";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("can0"), std::string::npos) << msg;
    EXPECT_NE(msg.find("120%"), std::string::npos) << msg;
  }
}

TEST(MotorManager, when_duplicate_can_ids_expect_refused) {
  auto c = config();
  c.motors[3].can_id = 1;
  FakeCanBus bus{{1, 2, 3, 4}};
  EXPECT_THROW(MiniCheetahMotorSet(bus, c), std::invalid_argument);
}

TEST(MotorManager, when_enabled_expect_enter_motor_mode_per_motor_and_no_zeroing) {
  Rig r;
  r.motors.enable();
  ASSERT_EQ(r.bus.sent.size(), 4U);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(r.bus.sent[i].id, i + 1);
    EXPECT_EQ(last_byte(r.bus.sent[i]), 0xFC);
    EXPECT_TRUE(r.bus.firmware[i].motor_mode());
    EXPECT_EQ(r.bus.firmware[i].stats().zeros, 0U);
  }
}

TEST(MotorManager, when_motor_never_answers_enable_expect_error_naming_it) {
  Rig r;
  r.bus.silent.insert(3);
  try {
    r.motors.enable();
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("wheel_left (CAN id 0x03"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(r.motors.enabled());
}

TEST(MotorManager, when_zeroing_configured_and_standstill_expect_set_zero_after_enter) {
  auto c = config();
  c.zero_on_enable = true;
  FakeCanBus bus{{1, 2, 3, 4}};
  bus.joints[0].position_rad = 0.7;
  MiniCheetahMotorSet m(bus, c);
  m.enable();
  ASSERT_EQ(bus.sent.size(), 8U);
  EXPECT_EQ(last_byte(bus.sent[0]), 0xFC);
  EXPECT_EQ(last_byte(bus.sent[1]), 0xFE);
  EXPECT_DOUBLE_EQ(bus.firmware[0].zero_offset_rad(), 0.7);
}

TEST(MotorManager, when_zeroing_configured_but_motor_moving_expect_refused) {
  auto c = config();
  c.zero_on_enable = true;
  FakeCanBus bus{{1, 2, 3, 4}};
  bus.joints[1].velocity_radps = 2.0;
  MiniCheetahMotorSet m(bus, c);
  EXPECT_THROW(m.enable(), std::runtime_error);
  EXPECT_EQ(bus.firmware[1].stats().zeros, 0U);
}

TEST(MotorManager, when_cycle_expect_one_command_and_one_reply_per_motor) {
  Rig r;
  r.motors.enable();
  r.bus.sent.clear();
  r.bus.joints[2].velocity_radps = 3.0;
  MotorSetCommand cmd;
  cmd.motors[2].torque_ff_nm = 2.0;
  EXPECT_EQ(r.motors.cycle(cmd, 1'000'000, r.reading), DeviceStatus::kOk);
  ASSERT_EQ(r.bus.sent.size(), 4U);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(r.bus.sent[i].id, i + 1);
    EXPECT_TRUE(r.reading.motors[i].fresh);
    EXPECT_EQ(r.reading.motor_faults[i], 0U);
  }
  EXPECT_NEAR(r.bus.firmware[2].command().torque_ff_nm, 2.0, 36.0 / 4095);
  EXPECT_NEAR(r.reading.motors[2].velocity_radps, 3.0, 130.0 / 4095);
  EXPECT_EQ(r.motors.stats(Motor::kWheelLeft).replies, 2U);  // enable + cycle
}

TEST(MotorManager, when_direction_negative_expect_command_and_reading_mirrored) {
  auto c = config();
  c.motors[3].direction = -1.0;
  FakeCanBus bus{{1, 2, 3, 4}};
  bus.joints[3].velocity_radps = 5.0;
  MiniCheetahMotorSet m(bus, c);
  m.enable();
  MotorSetCommand cmd;
  cmd.motors[3].torque_ff_nm = 4.0;
  MotorSetReading reading;
  m.cycle(cmd, 1, reading);
  EXPECT_NEAR(bus.firmware[3].command().torque_ff_nm, -4.0, 36.0 / 4095);
  EXPECT_NEAR(reading.motors[3].velocity_radps, -5.0, 130.0 / 4095);
}

TEST(MotorManager, when_motor_goes_silent_expect_no_reply_fault_within_three_cycles) {
  Rig r;
  r.motors.enable();
  EXPECT_EQ(r.run(5), DeviceStatus::kOk);
  r.bus.silent.insert(2);  // hip_right stops answering
  EXPECT_EQ(r.run(1), DeviceStatus::kDegraded);
  EXPECT_EQ(r.reading.motor_faults[1], 0U);
  EXPECT_FALSE(r.reading.motors[1].fresh);
  EXPECT_EQ(r.run(1), DeviceStatus::kDegraded);
  EXPECT_EQ(r.run(1), DeviceStatus::kFault) << "third silent cycle must raise the fault";
  EXPECT_EQ(r.reading.motor_faults[1], satyrr::robot::kMotorFaultNoReply);
  EXPECT_EQ(r.reading.missed_replies[1], 3U);
  EXPECT_EQ(r.reading.motor_faults[0], 0U);
  EXPECT_EQ(r.reading.missed_replies[0], 0U);
  // latched: answering again does not clear it
  r.bus.silent.clear();
  EXPECT_EQ(r.run(1), DeviceStatus::kFault);
  EXPECT_TRUE(r.reading.motors[1].fresh);
  EXPECT_EQ(r.reading.motor_faults[1], satyrr::robot::kMotorFaultNoReply);
}

TEST(MotorManager, when_one_reply_misses_its_deadline_expect_counted_missed_then_late_not_fault) {
  Rig r;
  r.motors.enable();
  r.bus.delay_next.insert(4);
  EXPECT_EQ(r.run(1), DeviceStatus::kDegraded);
  EXPECT_EQ(r.motors.stats(Motor::kWheelRight).missed_replies, 1U);
  EXPECT_EQ(r.run(1), DeviceStatus::kOk);
  EXPECT_EQ(r.motors.stats(Motor::kWheelRight).late_replies, 1U);
  EXPECT_EQ(r.motors.stats(Motor::kWheelRight).consecutive_missed, 0U);
}

TEST(MotorManager, when_bus_off_expect_fault_and_error_passive_degraded) {
  Rig r;
  r.motors.enable();
  r.bus.inject(satyrr::robot::kBusFaultErrorPassive);
  EXPECT_EQ(r.run(1), DeviceStatus::kDegraded);
  r.bus.inject(satyrr::robot::kBusFaultBusOff);
  EXPECT_EQ(r.run(1), DeviceStatus::kFault);
  EXPECT_TRUE(r.reading.bus_faults & satyrr::robot::kBusFaultBusOff);
}

TEST(MotorManager, when_not_enabled_expect_fault_and_nothing_sent) {
  Rig r;
  EXPECT_EQ(r.run(1), DeviceStatus::kFault);
  EXPECT_TRUE(r.bus.sent.empty());
  EXPECT_EQ(r.reading.motor_faults[0], satyrr::robot::kMotorFaultNotEnabled);
}

TEST(MotorManager, when_disabled_expect_zero_command_then_exit_motor_mode) {
  Rig r;
  r.motors.enable();
  MotorSetCommand cmd;
  for (auto& m : cmd.motors) m.torque_ff_nm = 5.0;
  r.motors.cycle(cmd, 1, r.reading);
  r.bus.sent.clear();
  r.motors.disable();
  ASSERT_EQ(r.bus.sent.size(), 8U);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(r.bus.sent[i].id, i + 1);
    EXPECT_EQ(r.bus.sent[i], encode_command(static_cast<std::uint32_t>(i + 1), {}, MotorRanges{}));
    EXPECT_EQ(last_byte(r.bus.sent[4 + i]), 0xFD);
    EXPECT_FALSE(r.bus.firmware[i].motor_mode());
  }
  EXPECT_FALSE(r.motors.enabled());
}
