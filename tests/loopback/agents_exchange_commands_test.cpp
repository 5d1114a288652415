// Whole-system test: robot_agent and hmi_agent as separate processes over real Fast DDS on
// this machine; the HMI's commands must come back echoed in RobotState.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "satyrr/testing/process.hpp"

namespace {

using satyrr::testing::ChildProcess;

TEST(AgentsLoopback, when_both_agents_run_10s_expect_at_least_99_5_percent_of_commands_echoed) {
  const std::string dir = satyrr::testing::make_temp_dir("loopback");
  const std::string domain = std::to_string(SATYRR_TEST_DOMAIN_ID);
  ChildProcess robot(SATYRR_ROBOT_AGENT,
                     {"-c", SATYRR_CONFIG_DIR "/robot.yaml", "--domain-id", domain, "--duration",
                      "14", "-q", "--summary-file", dir + "/robot.yaml", "--state-dir", dir},
                     dir + "/robot");
  ChildProcess hmi(SATYRR_HMI_AGENT,
                   {"-c", SATYRR_CONFIG_DIR "/hmi.yaml", "--domain-id", domain, "--duration", "12",
                    "-q", "--summary-file", dir + "/hmi.yaml"},
                   dir + "/hmi");
  const auto hmi_rc = hmi.wait(30);
  const auto robot_rc = robot.wait(30);
  ASSERT_TRUE(hmi_rc.has_value()) << "hmi_agent did not stop";
  ASSERT_TRUE(robot_rc.has_value()) << "robot_agent did not stop";
  ASSERT_EQ(*hmi_rc, 0) << hmi.stderr_text();
  ASSERT_EQ(*robot_rc, 0) << robot.stderr_text();

  const YAML::Node h = YAML::LoadFile(dir + "/hmi.yaml")["hmi_agent"];
  const YAML::Node r = YAML::LoadFile(dir + "/robot.yaml")["robot_agent"];
  const auto sent = h["commands"]["sent"].as<std::uint64_t>();
  const auto received = h["commands"]["robot_received_unique"].as<std::uint64_t>();
  const auto first = h["commands"]["robot_first_seq"].as<std::uint64_t>();
  const auto highest = h["commands"]["robot_highest_seq"].as<std::uint64_t>();
  ASSERT_GT(first, 0U) << "no RobotState echoed the HMI's session";
  const auto span = highest - first + 1;
  // ~12 s at 1 kHz, minus discovery time.
  EXPECT_GE(span, 10000U) << "the link was up for less than 10 s of commands";
  EXPECT_GE(static_cast<double>(received) / static_cast<double>(span), 0.995)
      << received << " of " << span << " commands (seq " << first << ".." << highest << ", " << sent
      << " sent)";
  EXPECT_EQ(r["commands"]["session_id"].as<std::uint64_t>(), h["session_id"].as<std::uint64_t>());
  // The 833 Hz loop consumes most of them (the rest are superseded in the latest-value slot).
  EXPECT_GT(r["commands"]["used_by_loop"].as<std::uint64_t>(), 6000U);
  EXPECT_GT(h["robot_states_received"].as<std::uint64_t>(), 8000U);
  // The robot's link monitor agrees: at most 0.5 % of the commands lost on the wire.
  EXPECT_LE(r["link"]["loss_percent_total"].as<double>(), 0.5);
  EXPECT_LE(h["link"]["loss_percent_total"].as<double>(), 0.5);
}

}  // namespace
