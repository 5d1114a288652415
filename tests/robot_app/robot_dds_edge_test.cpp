// The robot's DDS edge converts each IDL sample once into the loop's plain structs.
#include "robot_dds_edge.hpp"

#include <gtest/gtest.h>

namespace satyrr::robot {
namespace {
namespace msg = satyrr::wire;

msg::TeleopCommand acceleration_command() {
  msg::TeleopCommand m;
  m.mode(msg::COMMAND_MODE_ACCELERATION);
  m.forward_velocity_mps(0.25);
  m.yaw_rate_radps(-0.5);
  m.tilt_des_rad(0.02);
  m.tilt_des_rate_radps(0.1);
  m.tilt_des_accel_radps2(-0.3);
  m.arm_request(true);
  return m;
}

TEST(RobotDdsEdge, when_teleop_command_converted_expect_every_setpoint_field_and_mode) {
  const TeleopSetpoint s = to_setpoint(acceleration_command());
  EXPECT_EQ(s.mode, TeleopMode::kAcceleration);
  EXPECT_EQ(s.forward_velocity_mps, 0.25);
  EXPECT_EQ(s.yaw_rate_radps, -0.5);
  EXPECT_EQ(s.tilt_des_rad, 0.02);
  EXPECT_EQ(s.tilt_des_rate_radps, 0.1);
  EXPECT_EQ(s.tilt_des_accel_radps2, -0.3);
  EXPECT_TRUE(s.arm_request);
  msg::TeleopCommand v;
  v.mode(msg::COMMAND_MODE_VELOCITY);
  EXPECT_EQ(to_setpoint(v).mode, TeleopMode::kVelocity);
  v.mode(msg::COMMAND_MODE_STOP);
  EXPECT_EQ(to_setpoint(v).mode, TeleopMode::kStop);
}

TEST(RobotDdsEdge, when_teleop_mode_unknown_expect_stop) {
  msg::TeleopCommand m = acceleration_command();
  m.mode(static_cast<std::uint32_t>(7));
  EXPECT_EQ(to_setpoint(m).mode, TeleopMode::kStop);
}

TEST(RobotDdsEdge, when_received_command_converted_expect_header_reception_stamps_and_writer) {
  msg::TeleopCommand m = acceleration_command();
  m.header().session_id(0x1234);
  m.header().seq(99);
  m.header().sample_stamp_realtime_ns(1000);
  m.header().send_stamp_realtime_ns(2000);
  WriterId writer;
  writer.guid[0] = 1;
  writer.guid[15] = 0xFE;
  const dds::Received<msg::TeleopCommand> r{m, writer, 3000, 4000};
  const CommandSample s = to_command_sample(r);
  EXPECT_EQ(s.session_id, 0x1234U);
  EXPECT_EQ(s.seq, 99U);
  EXPECT_EQ(s.sample_stamp_realtime_ns, 1000);
  EXPECT_EQ(s.send_stamp_realtime_ns, 2000);
  EXPECT_EQ(s.receive_stamp_realtime_ns, 3000);
  EXPECT_EQ(s.receive_mono_ns, 4000);
  EXPECT_EQ(s.writer, writer);
  EXPECT_EQ(s.setpoint.mode, TeleopMode::kAcceleration);
  EXPECT_EQ(s.setpoint.tilt_des_rad, 0.02);
}

TEST(RobotDdsEdge,
     when_operator_control_converted_expect_session_estop_reset_count_end_and_enable_count) {
  msg::OperatorControl m;
  m.header().session_id(77);
  m.estop(true);
  m.estop_reset_count(3);
  m.session_ended(true);
  m.enable_count(9);
  const OperatorSample s = to_operator_sample(m);
  EXPECT_EQ(s.session_id, 77U);
  EXPECT_TRUE(s.estop);
  EXPECT_EQ(s.estop_reset_count, 3U);
  EXPECT_TRUE(s.session_ended);
  EXPECT_EQ(s.enable_count, 9U);
}

}  // namespace
}  // namespace satyrr::robot
