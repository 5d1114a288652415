// Both agents with `recording.enabled: true`: each leaves its own bag, fed by its own DDS
// edge (no participant or reader of its own): what the agent published (from its loop and
// status threads) and what it took (in its listeners), rows equal to the recorder's and the
// agent's own counts, nothing dropped, its record_summary.yaml; the run itself is the usual one.
#include <filesystem>

#include "recording_fixture.hpp"
#include "satyrr/topics/topic_table.hpp"

namespace {

using namespace satyrr::recorder::testing;

struct AgentBag {
  std::string path;
  std::map<std::string, std::uint64_t> rows;
};

// Own samples carry their write time as both stamps; received ones the writer's source stamp.
std::uint64_t rows_with_equal_stamps(const std::string& bag, const std::string& topic) {
  satyrr::recorder::BagReader r;
  std::string error;
  EXPECT_TRUE(r.open(bag, error)) << error;
  std::uint64_t n = 0;
  EXPECT_TRUE(r.for_each(
      [&](const satyrr::recorder::BagMessage& m) {
        if (r.topics()[m.topic].name == topic && m.recv_stamp_ns == m.source_stamp_ns) ++n;
        return true;
      },
      error));
  return n;
}

TEST(AgentRecording,
     when_both_agents_record_expect_each_bag_to_hold_what_its_agent_published_and_received) {
  const std::string dir = satyrr::testing::make_temp_dir("agent_recording");
  const std::string bags = dir + "/bags";
  const std::string d = std::to_string(SATYRR_TEST_DOMAIN_ID);
  const std::vector<std::string> rec = {"--set", "recording.enabled=true", "--set",
                                        "recording.dir=" + bags};
  std::vector<std::string> ra = {"-c",
                                 SATYRR_CONFIG_DIR "/robot.yaml",
                                 "--domain-id",
                                 d,
                                 "--duration",
                                 "10",
                                 "-q",
                                 "--state-dir",
                                 dir,
                                 "--summary-file",
                                 dir + "/robot_summary.yaml"};
  std::vector<std::string> ha = {"-c",
                                 SATYRR_CONFIG_DIR "/hmi.yaml",
                                 "--domain-id",
                                 d,
                                 "--duration",
                                 "8",
                                 "-q",
                                 "--summary-file",
                                 dir + "/hmi_summary.yaml"};
  ra.insert(ra.end(), rec.begin(), rec.end());
  ha.insert(ha.end(), rec.begin(), rec.end());
  ChildProcess robot(SATYRR_ROBOT_AGENT, ra, dir + "/robot");
  ChildProcess hmi(SATYRR_HMI_AGENT, ha, dir + "/hmi");
  const auto hr = hmi.wait(40);
  const auto rr = robot.wait(40);
  ASSERT_TRUE(hr && rr);
  ASSERT_EQ(*hr, 0) << hmi.stderr_text();
  ASSERT_EQ(*rr, 0) << robot.stderr_text();
  EXPECT_NE(robot.stderr_text().find("robot_agent: recording closed:"), std::string::npos)
      << robot.stderr_text();
  EXPECT_NE(hmi.stderr_text().find("hmi_agent: recording closed:"), std::string::npos)
      << hmi.stderr_text();

  AgentBag robot_bag, hmi_bag;
  int found = 0;
  for (const auto& e : std::filesystem::directory_iterator(bags)) {
    const std::string bag = e.path().string();
    const std::string name = e.path().filename().string();
    ASSERT_TRUE(name.rfind("robot_agent-", 0) == 0 || name.rfind("hmi_agent-", 0) == 0) << name;
    ++found;
    const YAML::Node s = YAML::LoadFile(bag + "/record_summary.yaml")["recording"];
    EXPECT_EQ(s["state"].as<std::string>(), "closed");
    const auto rows = rows_per_topic(bag);
    for (const auto& t : s["topics"]) {
      const std::string topic = t.first.as<std::string>();
      EXPECT_EQ(rows.at(topic), t.second["received"].as<std::uint64_t>()) << name << " " << topic;
      EXPECT_EQ(rows.at(topic), t.second["written"].as<std::uint64_t>()) << name << " " << topic;
      EXPECT_EQ(t.second["dropped_ring"].as<std::uint64_t>() +
                    t.second["dropped_write"].as<std::uint64_t>(),
                0U)
          << name << " " << topic;
    }
    satyrr::recorder::BagReader r;
    std::string error;
    ASSERT_TRUE(r.open(bag, error)) << error;
    for (const auto& f : r.files()) EXPECT_EQ(integrity_check(f), "ok") << f;
    (name.rfind("robot_agent-", 0) == 0 ? robot_bag : hmi_bag) = {bag, rows};
  }
  ASSERT_EQ(found, 2) << "one bag per agent";
  ASSERT_FALSE(robot_bag.path.empty());
  ASSERT_FALSE(hmi_bag.path.empty());

  const YAML::Node rs = YAML::LoadFile(dir + "/robot_summary.yaml")["robot_agent"];
  const YAML::Node hs = YAML::LoadFile(dir + "/hmi_summary.yaml")["hmi_agent"];
  // The robot's bag: the commands it took (one session, clean loopback: each once), the
  // operator controls it took, and its own RobotState stream (written from its loop).
  EXPECT_EQ(robot_bag.rows.at(satyrr::topics::dds_name(satyrr::topics::kTeleopCommand)),
            rs["commands"]["received_unique"].as<std::uint64_t>());
  EXPECT_EQ(robot_bag.rows.at(satyrr::topics::dds_name(satyrr::topics::kOperatorControl)),
            rs["commands"]["operator_controls_received"].as<std::uint64_t>());
  EXPECT_GT(robot_bag.rows.at(satyrr::topics::dds_name(satyrr::topics::kRobotState)), 6000U);
  EXPECT_EQ(
      rows_with_equal_stamps(robot_bag.path, satyrr::topics::dds_name(satyrr::topics::kRobotState)),
      robot_bag.rows.at(satyrr::topics::dds_name(satyrr::topics::kRobotState)))
      << "own samples: write time as both stamps";
  EXPECT_GT(robot_bag.rows.at(satyrr::topics::dds_name(satyrr::topics::kLinkStats)), 10U)
      << "its own and the HMI's LinkStats";
  EXPECT_EQ(robot_bag.rows.at(satyrr::topics::dds_name(satyrr::topics::kHello)), 2U)
      << "its own hello and the HMI's";
  EXPECT_EQ(robot_bag.rows.at(satyrr::topics::dds_name(satyrr::topics::kHmiState)), 0U)
      << "the robot neither writes nor reads HmiState";

  // The HMI's bag: every command it sent (from its loop), its HmiState and OperatorControl
  // streams, and the RobotStates it took.
  EXPECT_EQ(hmi_bag.rows.at(satyrr::topics::dds_name(satyrr::topics::kTeleopCommand)),
            hs["commands"]["sent"].as<std::uint64_t>());
  EXPECT_EQ(hmi_bag.rows.at(satyrr::topics::dds_name(satyrr::topics::kOperatorControl)),
            hs["operator_control"]["sent"].as<std::uint64_t>());
  EXPECT_GT(hmi_bag.rows.at(satyrr::topics::dds_name(satyrr::topics::kHmiState)), 500U);
  EXPECT_EQ(hmi_bag.rows.at(satyrr::topics::dds_name(satyrr::topics::kRobotState)),
            hs["robot_states_received"].as<std::uint64_t>());
  EXPECT_EQ(hmi_bag.rows.at(satyrr::topics::dds_name(satyrr::topics::kHello)), 2U);
  EXPECT_EQ(rows_with_equal_stamps(hmi_bag.path,
                                   satyrr::topics::dds_name(satyrr::topics::kTeleopCommand)),
            hmi_bag.rows.at(satyrr::topics::dds_name(satyrr::topics::kTeleopCommand)));
  EXPECT_LT(
      rows_with_equal_stamps(hmi_bag.path, satyrr::topics::dds_name(satyrr::topics::kRobotState)),
      hmi_bag.rows.at(satyrr::topics::dds_name(satyrr::topics::kRobotState)) / 10)
      << "received samples: reception and source stamps differ";

  // LinkStats both ways in both bags: the agent's own (write time as both stamps) and its peer's.
  for (const AgentBag* b : {&robot_bag, &hmi_bag}) {
    const std::uint64_t own =
        rows_with_equal_stamps(b->path, satyrr::topics::dds_name(satyrr::topics::kLinkStats));
    EXPECT_GT(own, 10U) << b->path << ": its own LinkStats";
    EXPECT_GT(b->rows.at(satyrr::topics::dds_name(satyrr::topics::kLinkStats)) - own, 10U)
        << b->path << ": its peer's LinkStats";
  }

  // Across the two: the robot took no more commands than the HMI sent, the HMI no more
  // RobotStates than the robot wrote; on a clean loopback nearly all of them.
  EXPECT_LE(robot_bag.rows.at(satyrr::topics::dds_name(satyrr::topics::kTeleopCommand)),
            hmi_bag.rows.at(satyrr::topics::dds_name(satyrr::topics::kTeleopCommand)));
  EXPECT_GT(robot_bag.rows.at(satyrr::topics::dds_name(satyrr::topics::kTeleopCommand)),
            hmi_bag.rows.at(satyrr::topics::dds_name(satyrr::topics::kTeleopCommand)) * 9 / 10);
  EXPECT_LE(hmi_bag.rows.at(satyrr::topics::dds_name(satyrr::topics::kRobotState)),
            robot_bag.rows.at(satyrr::topics::dds_name(satyrr::topics::kRobotState)));
  EXPECT_GT(hmi_bag.rows.at(satyrr::topics::dds_name(satyrr::topics::kRobotState)), 5000U);
}

}  // namespace
