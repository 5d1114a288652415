// Record the simulated operator's 4 m drive (domain D), then replay the bag's command stream
// into a fresh simulated robot (domain D + 1) as a new session: the replayed robot ends within
// 2 % of the recorded distance. Replay on a non-loopback profile is refused (exit 2).
#include <csignal>

#include "recording_fixture.hpp"

namespace {

using namespace satyrr::recorder::testing;

TEST(
    Replay,
    when_a_recorded_4m_drive_is_replayed_into_a_fresh_simulated_robot_expect_the_distance_within_2_percent) {
  const std::string dir = satyrr::testing::make_temp_dir("replay");
  const std::string bag = dir + "/drive";
  const int domain = SATYRR_TEST_DOMAIN_ID;
  {
    auto rec = start_recorder(dir, bag, domain);
    auto robot = start_robot(dir, domain, 18, "recorded_robot");
    auto hmi = start_hmi(dir, domain, 16);
    ASSERT_TRUE(hmi->wait(40).has_value());
    ASSERT_TRUE(robot->wait(40).has_value());
    rec->signal(SIGINT);
    const auto rc = rec->wait(30);
    ASSERT_TRUE(rc.has_value());
    ASSERT_EQ(*rc, 0) << rec->stderr_text();
  }
  auto robot = start_robot(dir, domain + 1, 30, "replayed_robot");
  int rc = 0;
  const std::string out = run_tool(
      SATYRR_BAG,
      {"replay", bag, "--profiles", SATYRR_PROFILES_FILE, "--domain-id", std::to_string(domain + 1),
       "--summary-file", dir + "/replay.yaml", "--tail-s", "3"},
      dir + "/replay", &rc, 60);
  ASSERT_EQ(rc, 0) << out;
  const YAML::Node s = YAML::LoadFile(dir + "/replay.yaml")["satyrr_bag_replay"];
  const double recorded = s["recorded_distance_m"].as<double>();
  const double replayed = s["replayed_distance_m"].as<double>();
  EXPECT_GT(recorded, 3.8) << "the recorded drive did not reach the 4 m mark";
  EXPECT_NEAR(replayed, recorded, 0.02 * recorded) << out;
  EXPECT_NE(s["session_id"].as<std::uint64_t>(), s["recorded_session_id"].as<std::uint64_t>());
  robot->signal(SIGTERM);
  robot->wait(20);

  const std::string refused = run_tool(
      SATYRR_BAG,
      {"replay", bag, "--profiles", SATYRR_PROFILES_FILE, "--profile", "satyrr_two_host_hmi"},
      dir + "/refused", &rc, 30);
  EXPECT_EQ(rc, 2) << refused;
  EXPECT_NE(refused.find("loopback profile"), std::string::npos) << refused;
}

}  // namespace
