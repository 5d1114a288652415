// Both agents with `recording.enabled: true`: each leaves its own bag with every topic it
// received, nothing dropped, and its record_summary.yaml; the run itself is the usual one.
#include <filesystem>

#include "recording_fixture.hpp"

namespace {

using namespace satyrr::recorder::testing;

TEST(AgentRecording, when_both_agents_record_expect_a_bag_each_with_rows_equal_received) {
  const std::string dir = satyrr::testing::make_temp_dir("agent_recording");
  const std::string bags = dir + "/bags";
  const std::string d = std::to_string(SATYRR_TEST_DOMAIN_ID);
  const std::vector<std::string> rec = {"--set", "recording.enabled=true", "--set", "recording.dir=" + bags};
  std::vector<std::string> ra = {"-c", SATYRR_CONFIG_DIR "/robot.yaml", "--domain-id", d, "--duration", "10", "-q",
                                 "--state-dir", dir, "--summary-file", dir + "/robot_summary.yaml"};
  std::vector<std::string> ha = {"-c", SATYRR_CONFIG_DIR "/hmi.yaml", "--domain-id", d, "--duration", "8", "-q",
                                 "--summary-file", dir + "/hmi_summary.yaml"};
  ra.insert(ra.end(), rec.begin(), rec.end());
  ha.insert(ha.end(), rec.begin(), rec.end());
  ChildProcess robot(SATYRR_ROBOT_AGENT, ra, dir + "/robot");
  ChildProcess hmi(SATYRR_HMI_AGENT, ha, dir + "/hmi");
  const auto hr = hmi.wait(40);
  const auto rr = robot.wait(40);
  ASSERT_TRUE(hr && rr);
  ASSERT_EQ(*hr, 0) << hmi.stderr_text();
  ASSERT_EQ(*rr, 0) << robot.stderr_text();
  EXPECT_NE(robot.stderr_text().find("robot_agent: recording closed:"), std::string::npos) << robot.stderr_text();
  EXPECT_NE(hmi.stderr_text().find("hmi_agent: recording closed:"), std::string::npos) << hmi.stderr_text();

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
      EXPECT_EQ(t.second["dropped_ring"].as<std::uint64_t>() + t.second["dropped_write"].as<std::uint64_t>(), 0U)
          << name << " " << topic;
    }
    EXPECT_GT(rows.at("satyrr/teleop_command"), 5000U) << name;
    EXPECT_GT(rows.at("satyrr/robot_state"), 4000U) << name;
    satyrr::recorder::BagReader r;
    std::string error;
    ASSERT_TRUE(r.open(bag, error)) << error;
    for (const auto& f : r.files()) EXPECT_EQ(integrity_check(f), "ok") << f;
  }
  EXPECT_EQ(found, 2) << "one bag per agent";
}

}  // namespace
