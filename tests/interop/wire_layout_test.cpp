// The wire layout, without a network: fastddsgen's C++ types (what the agents send) and
// CycloneDDS idlc's C types (tests/interop's client), both generated from idl/, agree on the
// type names DDS matches topics by and on every byte of plain CDR (XCDR1, little endian).
// The serialised sizes are pinned: a change of one is a change of the wire layout, which
// must come with a new protocol version in the type names (idl/README.md).
#include <gtest/gtest.h>
#include <satyrr_msgs/ForceFeedbackPubSubTypes.h>
#include <satyrr_msgs/HmiStatePubSubTypes.h>
#include <satyrr_msgs/LinkStatsPubSubTypes.h>
#include <satyrr_msgs/OperatorControlPubSubTypes.h>
#include <satyrr_msgs/PassivityPortPubSubTypes.h>
#include <satyrr_msgs/RobotStatePubSubTypes.h>
#include <satyrr_msgs/TeleopCommandPubSubTypes.h>

#include <cstdint>
#include <cstring>
#include <satyrr_msgs/wire.hpp>
#include <string>
#include <vector>

// CycloneDDS's CDR stream codec and the idlc-generated C types.
#include <dds/ddsi/ddsi_cdrstream.h>

#include "ForceFeedback.h"
#include "HmiState.h"
#include "LinkStats.h"
#include "OperatorControl.h"
#include "RobotState.h"
#include "TeleopCommand.h"
#include "satyrr/interop/wire_samples.hpp"
#include "satyrr_cyclone_wire.hpp"

namespace {

namespace msg = satyrr::wire;
namespace cy = satyrr::cyclone;
using eprosima::fastrtps::rtps::SerializedPayload_t;

constexpr std::uint32_t kXcdr1 = 1;  // CycloneDDS's CDR_ENC_VERSION_1
constexpr std::uint32_t kEncapsulationBytes = 4;

// Fast DDS's serialisation of `m`, without the 4-byte encapsulation header.
template <class PubSubType, class Msg>
std::vector<unsigned char> fastdds_bytes(Msg m) {
  PubSubType type;
  SerializedPayload_t payload(type.m_typeSize);
  EXPECT_TRUE(type.serialize(&m, &payload));
  // Encapsulation identifier on the wire: CDR_LE (00 01), plain CDR little endian.
  EXPECT_EQ(payload.data[0], 0x00);
  EXPECT_EQ(payload.data[1], 0x01);
  return {payload.data + kEncapsulationBytes, payload.data + payload.length};
}

template <class PubSubType, class Msg>
Msg fastdds_read(const std::vector<unsigned char>& cdr) {
  SerializedPayload_t payload(static_cast<std::uint32_t>(cdr.size() + kEncapsulationBytes));
  const unsigned char header[kEncapsulationBytes] = {0x00, 0x01, 0x00, 0x00};  // CDR_LE, no options
  std::memcpy(payload.data, header, kEncapsulationBytes);
  std::memcpy(payload.data + kEncapsulationBytes, cdr.data(), cdr.size());
  payload.length = static_cast<std::uint32_t>(cdr.size() + kEncapsulationBytes);
  PubSubType type;
  Msg m;
  EXPECT_TRUE(type.deserialize(&payload, &m));
  return m;
}

template <class CMsg>
CMsg cyclone_read(const std::vector<unsigned char>& cdr, const dds_topic_descriptor_t& desc) {
  CMsg c{};
  dds_istream_t is;
  dds_istream_init(&is, static_cast<std::uint32_t>(cdr.size()), cdr.data(), kXcdr1);
  dds_stream_read(&is, reinterpret_cast<char*>(&c), desc.m_ops);
  EXPECT_EQ(is.m_index, cdr.size()) << "CycloneDDS read a different length";
  return c;
}

template <class CMsg>
std::vector<unsigned char> cyclone_bytes(const CMsg& c, const dds_topic_descriptor_t& desc) {
  dds_ostream_t os;
  dds_ostream_init(&os, 1024, kXcdr1);
  dds_stream_write(&os, reinterpret_cast<const char*>(&c), desc.m_ops);
  std::vector<unsigned char> out(os.m_buffer, os.m_buffer + os.m_index);
  dds_ostream_fini(&os);
  return out;
}

template <class PubSubType>
std::string fastdds_name() {
  PubSubType t;
  return t.getName();
}

TEST(WireLayout, when_both_generators_compile_idl_expect_the_same_type_names) {
  EXPECT_EQ(fastdds_name<msg::TeleopCommandPubSubType>(), cy::TeleopCommand_desc.m_typename);
  EXPECT_EQ(fastdds_name<msg::RobotStatePubSubType>(), cy::RobotState_desc.m_typename);
  EXPECT_EQ(fastdds_name<msg::OperatorControlPubSubType>(), cy::OperatorControl_desc.m_typename);
  EXPECT_EQ(fastdds_name<msg::LinkStatsPubSubType>(), cy::LinkStats_desc.m_typename);
  EXPECT_EQ(fastdds_name<msg::ForceFeedbackPubSubType>(), cy::ForceFeedback_desc.m_typename);
  EXPECT_EQ(fastdds_name<msg::HmiStatePubSubType>(), cy::HmiState_desc.m_typename);
  EXPECT_EQ(fastdds_name<msg::PassivityPortPubSubType>(),
            cy::PassivityPort_desc.m_typename);  // minor 1
  // ROS 2's DDS form, the protocol major in the package name (idl/README.md).
  const std::string v = "satyrr_v" + std::to_string(satyrr::kWireMajor) + "_msgs::msg::dds_::";
  EXPECT_EQ(std::string(satyrr::kWirePackage) + "::msg::dds_::", v);
  EXPECT_EQ(fastdds_name<msg::TeleopCommandPubSubType>(), v + "TeleopCommand_");
  EXPECT_EQ(fastdds_name<msg::RobotStatePubSubType>(), v + "RobotState_");
}

TEST(WireLayout, when_idlc_compiles_idl_expect_every_topic_type_plain_cdr) {
  // @final: XCDR1 suffices (an @appendable type would need XCDR2, which Fast DDS 2.9 lacks).
  for (const dds_topic_descriptor_t* d :
       {&cy::TeleopCommand_desc, &cy::RobotState_desc, &cy::OperatorControl_desc,
        &cy::LinkStats_desc, &cy::ForceFeedback_desc, &cy::HmiState_desc,
        &cy::PassivityPort_desc}) {
    EXPECT_EQ(dds_stream_minimum_xcdr_version(d->m_ops), 1U) << d->m_typename;
  }
}

TEST(WireLayout, when_fast_dds_serialises_expect_the_pinned_plain_cdr_sizes) {
  // Fixed-size types: the size does not depend on the values.
  EXPECT_EQ(fastdds_bytes<msg::TeleopCommandPubSubType>(msg::TeleopCommand{}).size(),
            88U);  // v2: + operator_checkin_count (81 + 3 padding + 4)
  EXPECT_EQ(fastdds_bytes<msg::RobotStatePubSubType>(msg::RobotState{}).size(),
            248U);  // v2: + top_speed_mps, max_yaw_rate_radps (232 + 16)
  EXPECT_EQ(fastdds_bytes<msg::OperatorControlPubSubType>(msg::OperatorControl{}).size(),
            48U);  // + enable_count (issue 14)
  EXPECT_EQ(fastdds_bytes<msg::LinkStatsPubSubType>(msg::LinkStats{}).size(),
            312U);  // + foreign_writer, implausible_seq
  EXPECT_EQ(fastdds_bytes<msg::ForceFeedbackPubSubType>(msg::ForceFeedback{}).size(), 88U);
  EXPECT_EQ(fastdds_bytes<msg::HmiStatePubSubType>(msg::HmiState{}).size(), 190U);
  EXPECT_EQ(fastdds_bytes<msg::PassivityPortPubSubType>(msg::PassivityPort{}).size(),
            104U);  // minor 1 (issue 19)
}

TEST(WireLayout,
     when_cyclone_reads_a_fast_dds_teleop_command_expect_every_field_and_the_same_bytes_back) {
  const msg::TeleopCommand m = satyrr::interop::sample_command();
  const auto cdr = fastdds_bytes<msg::TeleopCommandPubSubType>(m);
  const auto c = cyclone_read<cy::TeleopCommand>(cdr, cy::TeleopCommand_desc);
  EXPECT_EQ(c.header.session_id, m.header().session_id());
  EXPECT_EQ(c.header.seq, m.header().seq());
  EXPECT_EQ(c.header.sample_stamp_realtime_ns, m.header().sample_stamp_realtime_ns());
  EXPECT_EQ(c.header.send_stamp_realtime_ns, m.header().send_stamp_realtime_ns());
  EXPECT_EQ(static_cast<int>(c.mode), static_cast<int>(m.mode()));
  EXPECT_EQ(static_cast<int>(c.source), static_cast<int>(m.source()));
  EXPECT_EQ(c.forward_velocity_mps, m.forward_velocity_mps());
  EXPECT_EQ(c.yaw_rate_radps, m.yaw_rate_radps());
  EXPECT_EQ(c.tilt_des_rad, m.tilt_des_rad());
  EXPECT_EQ(c.tilt_des_rate_radps, m.tilt_des_rate_radps());
  EXPECT_EQ(c.tilt_des_accel_radps2, m.tilt_des_accel_radps2());
  EXPECT_EQ(c.arm_request, m.arm_request());
  EXPECT_EQ(cyclone_bytes(c, cy::TeleopCommand_desc), cdr);
}

TEST(WireLayout,
     when_cyclone_reads_a_fast_dds_robot_state_expect_every_field_and_the_same_bytes_back) {
  const msg::RobotState m = satyrr::interop::sample_state();
  const auto cdr = fastdds_bytes<msg::RobotStatePubSubType>(m);
  const auto c = cyclone_read<cy::RobotState>(cdr, cy::RobotState_desc);
  EXPECT_EQ(c.header.session_id, m.header().session_id());
  EXPECT_EQ(c.header.seq, m.header().seq());
  EXPECT_EQ(c.echo.valid, m.echo().valid());
  EXPECT_EQ(c.echo.session_id, m.echo().session_id());
  EXPECT_EQ(c.echo.seq, m.echo().seq());
  EXPECT_EQ(c.echo.send_stamp_realtime_ns, m.echo().send_stamp_realtime_ns());
  EXPECT_EQ(c.echo.receive_stamp_realtime_ns, m.echo().receive_stamp_realtime_ns());
  EXPECT_EQ(c.cmd_received_count, m.cmd_received_count());
  EXPECT_EQ(c.cmd_first_seq, m.cmd_first_seq());
  EXPECT_EQ(c.cmd_highest_seq, m.cmd_highest_seq());
  EXPECT_EQ(static_cast<int>(c.safety_state), static_cast<int>(m.safety_state()));
  EXPECT_EQ(c.safety_reason, m.safety_reason());
  EXPECT_EQ(c.motors_damped, m.motors_damped());
  EXPECT_EQ(c.controller_session_id, m.controller_session_id());
  EXPECT_EQ(c.rejected_foreign_commands, m.rejected_foreign_commands());
  EXPECT_EQ(c.balance_valid, m.balance_valid());
  EXPECT_EQ(c.pitch_rad, m.pitch_rad());
  EXPECT_EQ(c.pitch_rate_radps, m.pitch_rate_radps());
  EXPECT_EQ(c.position_m, m.position_m());
  EXPECT_EQ(c.velocity_mps, m.velocity_mps());
  EXPECT_EQ(c.yaw_rad, m.yaw_rad());
  EXPECT_EQ(c.yaw_rate_radps, m.yaw_rate_radps());
  EXPECT_EQ(c.height_m, m.height_m());
  EXPECT_EQ(c.velocity_des_mps, m.velocity_des_mps());
  EXPECT_EQ(c.wheel_torque_nm[0], m.wheel_torque_nm()[0]);
  EXPECT_EQ(c.wheel_torque_nm[1], m.wheel_torque_nm()[1]);
  EXPECT_EQ(c.hip_torque_nm[0], m.hip_torque_nm()[0]);
  EXPECT_EQ(c.hip_torque_nm[1], m.hip_torque_nm()[1]);
  EXPECT_EQ(c.device_fault_flags, m.device_fault_flags());
  EXPECT_EQ(c.loop_overruns, m.loop_overruns());
  EXPECT_EQ(c.rejected_foreign_writer, m.rejected_foreign_writer());
  EXPECT_EQ(c.rejected_implausible_seq, m.rejected_implausible_seq());
  EXPECT_EQ(c.rejected_operator_control, m.rejected_operator_control());
  EXPECT_EQ(c.rejected_link_stats, m.rejected_link_stats());
  EXPECT_EQ(cyclone_bytes(c, cy::RobotState_desc), cdr);
}

TEST(WireLayout, when_cyclone_writes_an_operator_control_expect_fast_dds_to_read_every_field) {
  cy::OperatorControl c{};
  c.header.session_id = 0x0102030405060708ULL;
  c.header.seq = 42;
  c.header.sample_stamp_realtime_ns = 1'797'000'000'000'000'001LL;
  c.header.send_stamp_realtime_ns = 1'797'000'000'000'000'002LL;
  c.estop = true;
  c.estop_reset_count = 3;
  c.session_ended = true;
  c.enable_count = 7;
  const auto m = fastdds_read<msg::OperatorControlPubSubType, msg::OperatorControl>(
      cyclone_bytes(c, cy::OperatorControl_desc));
  EXPECT_EQ(m.header().session_id(), c.header.session_id);
  EXPECT_EQ(m.header().seq(), c.header.seq);
  EXPECT_EQ(m.header().sample_stamp_realtime_ns(), c.header.sample_stamp_realtime_ns);
  EXPECT_EQ(m.header().send_stamp_realtime_ns(), c.header.send_stamp_realtime_ns);
  EXPECT_TRUE(m.estop());
  EXPECT_EQ(m.estop_reset_count(), 3U);
  EXPECT_TRUE(m.session_ended());
  EXPECT_EQ(m.enable_count(), 7U);
}

}  // namespace
