// satyrr_record beside both agents for 10 s of loopback teleoperation: the bag holds exactly
// what the recorder says it received, per topic; no sequence gaps on a clean loopback; every
// file passes PRAGMA integrity_check; satyrr_bag info and export read it.
#include <csignal>

#include "recording_fixture.hpp"
#include "satyrr/recorder/bag_info.hpp"
#include "satyrr/topics/topic_table.hpp"

namespace {

using namespace satyrr::recorder;
using namespace satyrr::recorder::testing;

TEST(Recording,
     when_10s_of_loopback_teleoperation_are_recorded_expect_rows_equal_received_and_no_gaps) {
  const std::string dir = satyrr::testing::make_temp_dir("recording");
  const std::string bag = dir + "/run";
  const int domain = SATYRR_TEST_DOMAIN_ID;
  auto rec = start_recorder(dir, bag, domain);
  auto robot = start_robot(dir, domain, 14);
  auto hmi = start_hmi(dir, domain, 12);
  const auto hmi_rc = hmi->wait(40);
  const auto robot_rc = robot->wait(40);
  ASSERT_TRUE(hmi_rc && robot_rc) << "an agent did not stop";
  EXPECT_EQ(*hmi_rc, 0) << hmi->stderr_text();
  EXPECT_EQ(*robot_rc, 0) << robot->stderr_text();
  rec->signal(SIGINT);
  const auto rec_rc = rec->wait(30);
  ASSERT_TRUE(rec_rc.has_value()) << "satyrr_record did not stop on SIGINT";
  ASSERT_EQ(*rec_rc, 0) << rec->stderr_text();

  const YAML::Node s = YAML::LoadFile(dir + "/record_summary.yaml")["satyrr_record"];
  const auto rows = rows_per_topic(bag);
  for (const auto& t : s["topics"]) {
    const std::string name = t.first.as<std::string>();
    const auto received = t.second["received"].as<std::uint64_t>();
    EXPECT_EQ(rows.at(name), received)
        << name << ": rows in the bag vs the recorder's received count";
    EXPECT_EQ(t.second["written"].as<std::uint64_t>(), received) << name;
    EXPECT_EQ(t.second["dropped_ring"].as<std::uint64_t>(), 0U) << name;
    EXPECT_EQ(t.second["dropped_write"].as<std::uint64_t>(), 0U) << name;
  }
  // ~12 s of the HMI at 1 kHz and the robot at 833 Hz, minus discovery.
  EXPECT_GT(rows.at(satyrr::topics::dds_name(satyrr::topics::kTeleopCommand)), 9000U);
  EXPECT_GT(rows.at(satyrr::topics::dds_name(satyrr::topics::kRobotState)), 7500U);
  EXPECT_GT(rows.at(satyrr::topics::dds_name(satyrr::topics::kHmiState)), 900U);
  EXPECT_GT(rows.at(satyrr::topics::dds_name(satyrr::topics::kLinkStats)), 20U);
  EXPECT_GE(rows.at(satyrr::topics::dds_name(satyrr::topics::kOperatorControl)), 1U);
  EXPECT_GE(rows.at(satyrr::topics::dds_name(satyrr::topics::kHello)), 2U) << "both agents' hello";

  BagReader reader;
  std::string error;
  ASSERT_TRUE(reader.open(bag, error)) << error;
  for (const auto& f : reader.files()) EXPECT_EQ(integrity_check(f), "ok") << f;
  BagInfo info;
  ASSERT_TRUE(bag_info(reader, info, error)) << error;
  for (const auto& t : info.topics) {
    EXPECT_EQ(t.undecodable, 0U) << t.name;
    if (!t.has_seq || t.count == 0) continue;
    EXPECT_EQ(t.seq_gaps, 0U) << t.name << ": " << t.seq_gap_runs << " holes on a clean loopback";
    EXPECT_EQ(t.out_of_order, 0U) << t.name;
  }

  int rc = 0;
  const std::string text = run_tool(SATYRR_BAG, {"info", bag}, dir + "/info", &rc);
  EXPECT_EQ(rc, 0) << text;
  EXPECT_NE(text.find(std::string(satyrr::topics::dds_name(satyrr::topics::kTeleopCommand)) + ":"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("seq_gaps: 0"), std::string::npos) << text;
  const std::string exported =
      run_tool(SATYRR_BAG, {"export", "--csv", dir + "/csv", bag}, dir + "/export", &rc);
  EXPECT_EQ(rc, 0) << exported;
  const std::string csv = satyrr::testing::read_file(dir + "/csv/rt_satyrr_teleop_command.csv");
  EXPECT_EQ(static_cast<std::uint64_t>(std::count(csv.begin(), csv.end(), '\n')),
            rows.at(satyrr::topics::dds_name(satyrr::topics::kTeleopCommand)) + 1);
}

}  // namespace
