#pragma once
// A TeleopCommand and a RobotState with every field set to a distinct, non-zero value: the
// samples of the wire layout test and the codec benchmark.
#include <satyrr_msgs/RobotState.h>
#include <satyrr_msgs/TeleopCommand.h>

#include <satyrr_msgs/wire.hpp>

namespace satyrr::interop {

inline satyrr::wire::TeleopCommand sample_command() {
  satyrr::wire::TeleopCommand m;
  m.header().session_id(0x1234'5678'9abc'def0ULL);
  m.header().seq(123456);
  m.header().sample_stamp_realtime_ns(1'797'000'000'123'456'789LL);
  m.header().send_stamp_realtime_ns(1'797'000'000'123'556'789LL);
  m.mode(satyrr::wire::COMMAND_MODE_VELOCITY);
  m.source(satyrr::wire::INPUT_SOURCE_TORSO);
  m.forward_velocity_mps(0.8);
  m.yaw_rate_radps(-0.3);
  m.tilt_des_rad(0.01);
  m.tilt_des_rate_radps(0.02);
  m.tilt_des_accel_radps2(0.5);
  m.arm_request(true);
  return m;
}

inline satyrr::wire::RobotState sample_state() {
  satyrr::wire::RobotState m;
  m.header().session_id(0x0fed'cba9'8765'4321ULL);
  m.header().seq(99999);
  m.header().sample_stamp_realtime_ns(1'797'000'000'223'456'789LL);
  m.header().send_stamp_realtime_ns(1'797'000'000'223'556'789LL);
  m.echo().valid(true);
  m.echo().session_id(0x1234'5678'9abc'def0ULL);
  m.echo().seq(123456);
  m.echo().send_stamp_realtime_ns(1'797'000'000'123'556'789LL);
  m.echo().receive_stamp_realtime_ns(1'797'000'000'123'656'789LL);
  m.cmd_received_count(120000);
  m.cmd_first_seq(3);
  m.cmd_highest_seq(123456);
  m.safety_state(satyrr::wire::SAFETY_STATE_TELEOPERATED);
  m.safety_reason(7);
  m.motors_damped(true);
  m.controller_session_id(0x1234'5678'9abc'def0ULL);
  m.rejected_foreign_commands(4);
  m.balance_valid(true);
  m.pitch_rad(0.05);
  m.pitch_rate_radps(-0.1);
  m.position_m(1.25);
  m.velocity_mps(0.79);
  m.yaw_rad(0.2);
  m.yaw_rate_radps(-0.29);
  m.height_m(0.6);
  m.velocity_des_mps(0.8);
  m.wheel_torque_nm({1.5, 1.4});
  m.hip_torque_nm({-3.0, -3.1});
  m.device_fault_flags(0x10);
  m.loop_overruns(2);
  m.rejected_foreign_writer(11);
  m.rejected_implausible_seq(12);
  m.rejected_operator_control(13);
  m.rejected_link_stats(14);
  return m;
}

}  // namespace satyrr::interop
