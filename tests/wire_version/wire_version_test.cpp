// Agents of two protocol majors on one DDS domain (issue 13): robot_agent / hmi_agent speak
// SATYRR_WIRE_MAJOR (N), robot_agent_wire_vN+1 / hmi_agent_wire_vN+1 are the same sources
// with the IDL generated as module satyrr::msg::vN+1 (cmake/SatyrrWireFlavour.cmake). In
// both directions (older HMI -> newer robot, newer HMI -> older robot): no sample of a
// versioned type crosses (no command reaches the robot, no RobotState the HMI), each side
// names the other's protocol in its summary and on its status line (from the unversioned
// hello topic), and the robot never arms (command status "no compatible HMI"). The
// positive control runs the bumped pair together: it arms and drives, so the flavour itself
// works. (The current pair together: tests/loopback, e.g. agents_exchange_commands_test.)
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "satyrr/testing/process.hpp"

namespace {

using satyrr::testing::ChildProcess;

constexpr unsigned kOld = SATYRR_WIRE_MAJOR;
constexpr unsigned kNew = SATYRR_WIRE_TEST_MAJOR;

struct PairRun {
  YAML::Node robot;  // the robot_agent map of its summary
  YAML::Node hmi;
  std::string robot_stdout;
  std::string hmi_stdout;
};

// The robot runs 8 s, the HMI (started just after it) 10 s: at the robot's exit the HMI is
// still there, at the HMI's exit the robot has gone. Default configs (simulated pilot, auto arm).
PairRun run_pair(const std::string& robot_program, const std::string& hmi_program,
                 const std::string& tag) {
  const std::string dir = satyrr::testing::make_temp_dir("wire_version_" + tag);
  const std::string domain = std::to_string(SATYRR_TEST_DOMAIN_ID);
  ChildProcess robot(robot_program,
                     {"-c", SATYRR_CONFIG_DIR "/robot.yaml", "--domain-id", domain, "--duration",
                      "8", "--summary-file", dir + "/robot.yaml", "--state-dir", dir},
                     dir + "/robot");
  ChildProcess hmi(hmi_program,
                   {"-c", SATYRR_CONFIG_DIR "/hmi.yaml", "--domain-id", domain, "--duration", "10",
                    "--summary-file", dir + "/hmi.yaml"},
                   dir + "/hmi");
  const auto hmi_rc = hmi.wait(30);
  const auto robot_rc = robot.wait(30);
  PairRun r;
  EXPECT_TRUE(hmi_rc.has_value() && *hmi_rc == 0) << hmi.stderr_text();
  EXPECT_TRUE(robot_rc.has_value() && *robot_rc == 0) << robot.stderr_text();
  if (!hmi_rc || !robot_rc || *hmi_rc != 0 || *robot_rc != 0) return r;
  r.robot = YAML::LoadFile(dir + "/robot.yaml")["robot_agent"];
  r.hmi = YAML::LoadFile(dir + "/hmi.yaml")["hmi_agent"];
  r.robot_stdout = robot.stdout_text();
  r.hmi_stdout = hmi.stdout_text();
  return r;
}

// The summary's peer of `role` (exactly one expected).
YAML::Node peer(const YAML::Node& summary, const std::string& role) {
  YAML::Node found;
  int n = 0;
  for (const auto& p : summary["peers"]) {
    if (p["role"].as<std::string>() == role) {
      found = static_cast<const YAML::Node&>(p);
      ++n;
    }
  }
  EXPECT_EQ(n, 1) << "peers of role " << role << " in " << YAML::Dump(summary["peers"]);
  return found;
}

bool robot_ever_driven(const YAML::Node& robot) {
  for (const auto& t : robot["safety"]["transitions"]) {
    const auto s = t["state"].as<std::string>();
    if (s == "TELEOPERATED" || s == "DEGRADED") return true;
  }
  return false;
}

std::uint64_t total_deserialise_failures(const YAML::Node& summary) {
  std::uint64_t n = 0;
  for (const auto& kv : summary["deserialise_failures"]) n += kv.second.as<std::uint64_t>();
  return n;
}

// What both mismatch directions must show.
void expect_mismatch_refused(const PairRun& r, unsigned robot_major, unsigned hmi_major) {
  ASSERT_TRUE(r.robot && r.hmi) << "an agent failed";
  EXPECT_EQ(r.robot["protocol"]["major"].as<unsigned>(), robot_major);
  EXPECT_EQ(r.hmi["protocol"]["major"].as<unsigned>(), hmi_major);
  // No sample of a versioned type crossed, in either direction.
  EXPECT_EQ(r.robot["commands"]["received_unique"].as<std::uint64_t>(), 0U);
  EXPECT_EQ(r.robot["commands"]["used_by_loop"].as<std::uint64_t>(), 0U);
  EXPECT_EQ(r.robot["commands"]["session_id"].as<std::uint64_t>(), 0U);
  EXPECT_GT(r.hmi["commands"]["sent"].as<std::uint64_t>(), 5000U)
      << "the HMI did send its commands";
  EXPECT_EQ(r.hmi["robot_states_received"].as<std::uint64_t>(), 0U);
  EXPECT_EQ(r.hmi["commands"]["robot_received_unique"].as<std::uint64_t>(), 0U);
  EXPECT_EQ(total_deserialise_failures(r.robot), 0U) << "nothing was misread";
  EXPECT_EQ(total_deserialise_failures(r.hmi), 0U);
  // Each names the other's protocol (the hello topic is the same type for every major).
  const YAML::Node hmi_seen = peer(r.robot, "hmi");
  ASSERT_TRUE(hmi_seen);
  EXPECT_EQ(hmi_seen["protocol_major"].as<unsigned>(), hmi_major);
  EXPECT_EQ(hmi_seen["protocol"].as<std::string>(),
            "v" + std::to_string(hmi_major) + "." + std::to_string(SATYRR_WIRE_MINOR));
  EXPECT_EQ(hmi_seen["session_id"].as<std::uint64_t>(), r.hmi["session_id"].as<std::uint64_t>());
  EXPECT_FALSE(hmi_seen["compatible"].as<bool>());
  EXPECT_TRUE(hmi_seen["alive"].as<bool>()) << "the HMI outlives the robot";
  EXPECT_FALSE(hmi_seen["software_version"].as<std::string>().empty());
  const YAML::Node robot_seen = peer(r.hmi, "robot");
  ASSERT_TRUE(robot_seen);
  EXPECT_EQ(robot_seen["protocol_major"].as<unsigned>(), robot_major);
  EXPECT_EQ(robot_seen["session_id"].as<std::uint64_t>(),
            r.robot["session_id"].as<std::uint64_t>());
  EXPECT_FALSE(robot_seen["compatible"].as<bool>());
  EXPECT_FALSE(robot_seen["alive"].as<bool>()) << "the robot left first";
  // ... and on their status lines.
  const std::string robot_says = "INCOMPAT hmi v" + std::to_string(hmi_major);
  const std::string hmi_says = "INCOMPAT robot v" + std::to_string(robot_major);
  EXPECT_NE(r.robot_stdout.find(robot_says), std::string::npos) << r.robot_stdout;
  EXPECT_NE(r.hmi_stdout.find(hmi_says), std::string::npos) << r.hmi_stdout;
  EXPECT_NE(r.robot_stdout.find("ARM-REFUSED"), std::string::npos) << r.robot_stdout;
  // The robot balanced but never armed, and says why.
  EXPECT_FALSE(robot_ever_driven(r.robot)) << YAML::Dump(r.robot["safety"]);
  EXPECT_EQ(r.robot["safety"]["state"].as<std::string>(), "BALANCING");
  EXPECT_EQ(r.robot["safety"]["command_status"].as<std::string>(), "no compatible HMI");
}

TEST(WireVersion,
     when_an_older_hmi_meets_a_newer_robot_expect_no_commands_both_named_and_no_arming) {
  const PairRun r = run_pair(SATYRR_ROBOT_AGENT_NEW, SATYRR_HMI_AGENT, "old_hmi_new_robot");
  expect_mismatch_refused(r, kNew, kOld);
}

TEST(WireVersion,
     when_a_newer_hmi_meets_an_older_robot_expect_no_commands_both_named_and_no_arming) {
  const PairRun r = run_pair(SATYRR_ROBOT_AGENT, SATYRR_HMI_AGENT_NEW, "new_hmi_old_robot");
  expect_mismatch_refused(r, kOld, kNew);
}

// Positive control: the bumped flavours together exchange commands, see each other as
// compatible and arm, so the refusals above come from the version, not from the flavour.
TEST(WireVersion,
     when_both_agents_speak_the_newer_major_expect_commands_compatible_peers_and_arming) {
  const PairRun r = run_pair(SATYRR_ROBOT_AGENT_NEW, SATYRR_HMI_AGENT_NEW, "new_pair");
  ASSERT_TRUE(r.robot && r.hmi) << "an agent failed";
  EXPECT_EQ(r.robot["protocol"]["major"].as<unsigned>(), kNew);
  EXPECT_EQ(r.hmi["protocol"]["major"].as<unsigned>(), kNew);
  EXPECT_GT(r.robot["commands"]["received_unique"].as<std::uint64_t>(), 3000U);
  EXPECT_EQ(r.robot["commands"]["session_id"].as<std::uint64_t>(),
            r.hmi["session_id"].as<std::uint64_t>());
  EXPECT_GT(r.hmi["robot_states_received"].as<std::uint64_t>(), 3000U);
  EXPECT_TRUE(robot_ever_driven(r.robot)) << YAML::Dump(r.robot["safety"]);
  const YAML::Node hmi_seen = peer(r.robot, "hmi");
  ASSERT_TRUE(hmi_seen);
  EXPECT_TRUE(hmi_seen["compatible"].as<bool>());
  EXPECT_EQ(hmi_seen["protocol_major"].as<unsigned>(), kNew);
  const YAML::Node robot_seen = peer(r.hmi, "robot");
  ASSERT_TRUE(robot_seen);
  EXPECT_TRUE(robot_seen["compatible"].as<bool>());
  EXPECT_EQ(r.robot_stdout.find("INCOMPAT"), std::string::npos);
  EXPECT_EQ(r.hmi_stdout.find("INCOMPAT"), std::string::npos);
  EXPECT_EQ(total_deserialise_failures(r.robot), 0U);
  EXPECT_EQ(total_deserialise_failures(r.hmi), 0U);
}

}  // namespace
