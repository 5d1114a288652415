// Every field of every project type survives serialise -> store -> export: a sample with a
// distinct value in each field (encoded by the IDL, cdr_test_encoder.hpp) is first checked
// against the generated type (it deserialises and serialises back to the same bytes, so the
// run-time IDL layout is fastddsgen's), then stored in a bag and exported to CSV, whose
// columns and values must be exactly the fields and values put in.
#include <gtest/gtest.h>
#include <satyrr_hello/HelloPubSubTypes.h>
#include <satyrr_msgs/ForceFeedbackPubSubTypes.h>
#include <satyrr_msgs/HmiStatePubSubTypes.h>
#include <satyrr_msgs/LinkStatsPubSubTypes.h>
#include <satyrr_msgs/OperatorControlPubSubTypes.h>
#include <satyrr_msgs/PassivityPortPubSubTypes.h>
#include <satyrr_msgs/RobotStatePubSubTypes.h>
#include <satyrr_msgs/TeleopCommandPubSubTypes.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <map>
#include <satyrr_msgs/wire.hpp>
#include <sstream>

#include "cdr_test_encoder.hpp"
#include "satyrr/recorder/bag_reader.hpp"
#include "satyrr/recorder/bag_writer.hpp"
#include "satyrr/recorder/cdr_decoder.hpp"
#include "satyrr/recorder/csv_export.hpp"
#include "satyrr/recorder/project_topics.hpp"
#include "satyrr/testing/process.hpp"
#include "satyrr/topics/topic_table.hpp"

namespace {

using namespace satyrr::recorder;

template <typename PubSubType>
std::vector<std::uint8_t> generated_round_trip(const std::vector<std::uint8_t>& in) {
  PubSubType t;
  eprosima::fastrtps::rtps::SerializedPayload_t p(static_cast<std::uint32_t>(in.size()));
  std::memcpy(p.data, in.data(), in.size());
  p.length = static_cast<std::uint32_t>(in.size());
  typename PubSubType::type sample;
  if (!t.deserialize(&p, &sample)) return {};
  eprosima::fastrtps::rtps::SerializedPayload_t out(t.m_typeSize);
  if (!t.serialize(&sample, &out)) return {};
  return std::vector<std::uint8_t>(out.data, out.data + out.length);
}

const std::map<std::string,
               std::function<std::vector<std::uint8_t>(const std::vector<std::uint8_t>&)>>
    kGenerated = {
        {satyrr::topics::dds_name(satyrr::topics::kTeleopCommand),
         generated_round_trip<satyrr::wire::TeleopCommandPubSubType>},
        {satyrr::topics::dds_name(satyrr::topics::kRobotState),
         generated_round_trip<satyrr::wire::RobotStatePubSubType>},
        {satyrr::topics::dds_name(satyrr::topics::kHmiState),
         generated_round_trip<satyrr::wire::HmiStatePubSubType>},
        {satyrr::topics::dds_name(satyrr::topics::kLinkStats),
         generated_round_trip<satyrr::wire::LinkStatsPubSubType>},
        {satyrr::topics::dds_name(satyrr::topics::kForceFeedback),
         generated_round_trip<satyrr::wire::ForceFeedbackPubSubType>},
        {satyrr::topics::dds_name(satyrr::topics::kPassivityPortRobot),
         generated_round_trip<satyrr::wire::PassivityPortPubSubType>},
        {satyrr::topics::dds_name(satyrr::topics::kPassivityPortHmi),
         generated_round_trip<satyrr::wire::PassivityPortPubSubType>},
        {satyrr::topics::dds_name(satyrr::topics::kOperatorControl),
         generated_round_trip<satyrr::wire::OperatorControlPubSubType>},
        {satyrr::topics::dds_name(satyrr::topics::kHello),
         generated_round_trip<satyrr::hello::ProtocolHelloPubSubType>},
};

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

TEST(CsvExport, when_every_project_type_is_stored_and_exported_expect_every_field_back) {
  const std::string dir = satyrr::testing::make_temp_dir("csv_round_trip");
  std::vector<BagTopic> topics;
  for (const auto& t : project_topics())
    topics.push_back({satyrr::topics::resolve(t.name, satyrr::topics::kDefaultRobotName), t.type,
                      "", t.idl_definition});
  ASSERT_EQ(topics.size(), kGenerated.size())
      << "a project topic without its generated type in this test";

  std::vector<std::vector<std::uint8_t>> samples;
  std::vector<std::vector<std::string>> expected;
  for (const auto& t : topics) {
    IdlSchema schema;
    schema.add_ros2idl(t.idl_definition);
    satyrr::recorder::testing::CdrTestEncoder enc(schema);
    std::vector<std::uint8_t> bytes;
    std::vector<std::string> want;
    enc.encode(t.type, bytes, want);
    const auto back = kGenerated.at(t.name)(bytes);
    EXPECT_EQ(back, bytes) << t.name << ": the generated type does not reproduce the IDL layout";
    std::vector<std::string> decoded;
    const auto r = decode_cdr(schema, t.type, bytes.data(), bytes.size(), decoded);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.consumed, bytes.size()) << t.name;
    samples.push_back(bytes);
    expected.push_back(want);
  }

  BagWriter w;
  std::string error;
  ASSERT_TRUE(w.open({dir + "/bag", 1u << 20}, topics, error)) << error;
  for (std::size_t i = 0; i < topics.size(); ++i) {
    ASSERT_EQ(w.write(i, 1000 + static_cast<std::int64_t>(i), 500 + static_cast<std::int64_t>(i),
                      samples[i].data(), samples[i].size()),
              BagStatus::kOk);
  }
  ASSERT_EQ(w.close(), BagStatus::kOk) << w.last_error();

  BagReader bag;
  ASSERT_TRUE(bag.open(dir + "/bag", error)) << error;
  std::vector<CsvExportTopic> out;
  ASSERT_TRUE(export_csv(bag, dir + "/csv", out, error)) << error;
  ASSERT_EQ(out.size(), topics.size());
  for (std::size_t i = 0; i < topics.size(); ++i) {
    EXPECT_EQ(out[i].rows, 1U);
    std::ifstream f(out[i].file);
    std::string header, row;
    ASSERT_TRUE(std::getline(f, header) && std::getline(f, row)) << out[i].file;
    IdlSchema schema;
    schema.add_ros2idl(topics[i].idl_definition);
    auto want_cols = cdr_columns(schema, topics[i].type);
    want_cols.insert(want_cols.begin(), {"recv_stamp_realtime_ns", "source_stamp_realtime_ns"});
    EXPECT_EQ(split_csv_line(header), want_cols) << topics[i].name;
    auto want = expected[i];
    want.insert(want.begin(), {std::to_string(1000 + i), std::to_string(500 + i)});
    EXPECT_EQ(split_csv_line(row), want) << topics[i].name;
  }
}

TEST(CsvExport, when_robot_state_is_exported_expect_units_in_the_column_names) {
  const ProjectTopic* rs = nullptr;
  for (const auto& t : project_topics()) {
    if (t.name == std::string(satyrr::topics::kRobotState.name)) rs = &t;
  }
  ASSERT_NE(rs, nullptr);
  IdlSchema schema;
  schema.add_ros2idl(rs->idl_definition);
  const auto cols = cdr_columns(schema, rs->type);
  for (const char* c :
       {"header.seq", "header.send_stamp_realtime_ns", "velocity_mps", "velocity_des_mps",
        "pitch_rad", "yaw_rate_radps", "wheel_torque_nm[0]", "wheel_torque_nm[1]",
        "hip_torque_nm[1]", "echo.receive_stamp_realtime_ns", "safety_state"}) {
    EXPECT_NE(std::find(cols.begin(), cols.end(), c), cols.end()) << c;
  }
}

}  // namespace
