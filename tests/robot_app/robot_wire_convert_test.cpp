// The robot's wire conversions (robot_wire_convert), shared by robot_agent's DDS edge and the
// experiment harness: what arrives into the loop's samples, a step's output into what the
// robot publishes.
#include "robot_wire_convert.hpp"

#include <gtest/gtest.h>

namespace satyrr::robot {
namespace {
namespace msg = satyrr::wire;

WriterId writer_with(std::uint8_t entity) {
  WriterId w;
  w.guid[0] = 0xAB;
  w.guid[15] = entity;
  return w;
}

TEST(RobotWireConvert, when_command_converted_expect_header_given_writer_and_reception_stamps) {
  msg::TeleopCommand m;
  m.header().session_id(0x55);
  m.header().seq(7);
  m.header().sample_stamp_realtime_ns(100);
  m.header().send_stamp_realtime_ns(200);
  m.mode(msg::COMMAND_MODE_VELOCITY);
  m.forward_velocity_mps(0.4);
  const CommandSample s = to_command_sample(m, writer_with(1), 300, 400);
  EXPECT_EQ(s.session_id, 0x55U);
  EXPECT_EQ(s.seq, 7U);
  EXPECT_EQ(s.sample_stamp_realtime_ns, 100);
  EXPECT_EQ(s.send_stamp_realtime_ns, 200);
  EXPECT_EQ(s.receive_stamp_realtime_ns, 300);
  EXPECT_EQ(s.receive_mono_ns, 400);
  EXPECT_EQ(s.writer, writer_with(1));
  EXPECT_EQ(s.setpoint.mode, TeleopMode::kVelocity);
  EXPECT_EQ(s.setpoint.forward_velocity_mps, 0.4);
}

TEST(RobotWireConvert, when_operator_control_converted_with_writer_expect_writer_and_rx_stamp) {
  msg::OperatorControl m;
  m.header().session_id(9);
  m.estop(true);
  m.enable_count(2);
  const OperatorSample s = to_operator_sample(m, writer_with(2), 1234);
  EXPECT_EQ(s.session_id, 9U);
  EXPECT_TRUE(s.estop);
  EXPECT_EQ(s.enable_count, 2U);
  EXPECT_EQ(s.writer, writer_with(2));
  EXPECT_EQ(s.receive_mono_ns, 1234);
}

TEST(RobotWireConvert, when_port_is_the_hmis_expect_report_else_nothing) {
  msg::PassivityPort m;
  m.header().session_id(42);
  m.side(msg::PASSIVITY_PORT_HMI);
  m.valid(true);
  m.energy_in_j(1.5);
  agent::PeerPortReport r;
  ASSERT_TRUE(to_hmi_port_report(m, 777, r));
  EXPECT_EQ(r.session_id, 42U);
  EXPECT_EQ(r.energy_in_j, 1.5);
  EXPECT_TRUE(r.valid);
  EXPECT_EQ(r.rx_mono_ns, 777);
  m.side(msg::PASSIVITY_PORT_ROBOT);
  m.energy_in_j(9.0);
  EXPECT_FALSE(to_hmi_port_report(m, 888, r));
  EXPECT_EQ(r.energy_in_j, 1.5);
}

TEST(RobotWireConvert,
     when_step_output_filled_expect_state_estimate_reference_torques_and_damping) {
  RobotStepOutput out;
  out.safety.state = safety::SafetyState::kTeleoperated;
  out.safety.reason = safety::SafetyReason::kNone;
  out.safety.controller_session_id = 0x77;
  out.safety.motor_mode = safety::MotorMode::kBalancing;
  out.control.estimate.valid = true;
  out.control.estimate.pitch_rad = 0.01;
  out.control.estimate.x_m = 1.25;
  out.control.estimate.xd_mps = 0.5;
  out.control.estimate.height_m = 0.4;
  out.control.reference.xd_mps = 0.6;
  out.control.wheel_torque_nm = {1.0, -1.0};
  out.control.hip_torque_nm = {2.0, -2.0};
  msg::RobotState m;
  fill_robot_state(out, m);
  EXPECT_EQ(m.safety_state(), msg::SAFETY_STATE_TELEOPERATED);
  EXPECT_EQ(m.safety_reason(), static_cast<std::uint32_t>(safety::SafetyReason::kNone));
  EXPECT_EQ(m.controller_session_id(), 0x77U);
  EXPECT_FALSE(m.motors_damped());
  EXPECT_TRUE(m.balance_valid());
  EXPECT_EQ(m.pitch_rad(), 0.01);
  EXPECT_EQ(m.position_m(), 1.25);
  EXPECT_EQ(m.velocity_mps(), 0.5);
  EXPECT_EQ(m.height_m(), 0.4);
  EXPECT_EQ(m.velocity_des_mps(), 0.6);
  EXPECT_EQ(m.wheel_torque_nm()[1], -1.0);
  EXPECT_EQ(m.hip_torque_nm()[0], 2.0);
  out.safety.motor_mode = safety::MotorMode::kDamped;
  fill_robot_state(out, m);
  EXPECT_TRUE(m.motors_damped());
}

TEST(RobotWireConvert, when_force_feedback_not_valid_expect_zero_force) {
  msg::ForceFeedback m;
  fill_force_feedback(true, 12.5, m);
  EXPECT_TRUE(m.valid());
  EXPECT_EQ(m.force_n()[0], 12.5);
  EXPECT_EQ(m.force_n()[1], 0.0);
  fill_force_feedback(false, 12.5, m);
  EXPECT_FALSE(m.valid());
  EXPECT_EQ(m.force_n()[0], 0.0);
}

TEST(RobotWireConvert, when_robot_port_filled_expect_robot_side_flows_and_energies) {
  passivity::PortEnergies e;
  e.energy_in_j = 3.0;
  e.dissipated_j = 0.5;
  msg::PassivityPort m;
  fill_robot_port({true, 4.0, 0.3, 0, 0.0}, e, m);
  EXPECT_EQ(m.side(), msg::PASSIVITY_PORT_ROBOT);
  EXPECT_TRUE(m.valid());
  EXPECT_EQ(m.effort_n(), 4.0);
  EXPECT_EQ(m.flow_mps(), 0.3);
  EXPECT_EQ(m.energy_in_j(), 3.0);
  EXPECT_EQ(m.dissipated_j(), 0.5);
}

}  // namespace
}  // namespace satyrr::robot
