// Whole-system test: teleoperation holds while `stress-ng --cpu 2` loads both cores at normal
// priority for the whole 30 s run. The DDS threads run SCHED_FIFO below the loops
// (realtime.dds_sched_fifo_priority), so the commands keep arriving on time:
//   no SAFE_STOP and no DEGRADED, zero command loss, the age of the command the robot used
//   p99.9 < 20 ms and max below safety.command_stale_s (100 ms).
// It fails, not skips, when SCHED_FIFO was refused (read from the kernel) or stress-ng is
// missing (deploy/install-deps.sh installs it).
#include <gtest/gtest.h>
#include <sched.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <csignal>
#include <iostream>
#include <string>
#include <thread>

#include "satyrr/testing/process.hpp"
#include "satyrr/testing/thread_sched.hpp"

namespace {

using satyrr::testing::ChildProcess;

constexpr const char* kStressNg = "/usr/bin/stress-ng";
constexpr double kCommandStaleMs = 100.0;  // deploy/config/robot.yaml safety.command_stale_s

// Every thread of the agent is SCHED_FIFO but the main one.
void expect_realtime(const ChildProcess& p, const char* agent) {
  SCOPED_TRACE(agent);
  int fifo = 0;
  for (const auto& t : satyrr::testing::read_thread_sched(p.pid())) {
    if (!t.read_ok || t.tid == p.pid()) continue;
    EXPECT_EQ(t.policy, SCHED_FIFO) << satyrr::testing::describe(t);
    ++fifo;
  }
  EXPECT_GE(fifo, 2) << "loop and DDS threads";
}

TEST(
    TeleopUnderStress,
    when_stress_ng_loads_both_cores_for_30s_expect_no_safe_stop_no_degraded_no_loss_fresh_commands) {
  ASSERT_EQ(access(kStressNg, X_OK), 0) << kStressNg << " missing: run deploy/install-deps.sh";
  const std::string dir = satyrr::testing::make_temp_dir("stress");
  const std::string domain = std::to_string(SATYRR_TEST_DOMAIN_ID);
  ChildProcess stress(kStressNg, {"--cpu", "2", "--timeout", "45s", "--quiet"}, dir + "/stress");
  std::this_thread::sleep_for(std::chrono::seconds(1));  // the load is on before the agents start
  ChildProcess robot(SATYRR_ROBOT_AGENT,
                     {"-c", SATYRR_CONFIG_DIR "/robot.yaml", "--domain-id", domain, "--duration",
                      "32", "-q", "--summary-file", dir + "/robot.yaml", "--state-dir", dir},
                     dir + "/robot");
  ChildProcess hmi(SATYRR_HMI_AGENT,
                   {"-c", SATYRR_CONFIG_DIR "/hmi.yaml", "--domain-id", domain, "--duration", "34",
                    "-q", "--summary-file", dir + "/hmi.yaml"},
                   dir + "/hmi");
  // The robot stops first, so its summary covers teleoperation only (no "session ended"
  // SAFE_STOP, no ageing last command after the HMI is gone).
  std::this_thread::sleep_for(std::chrono::seconds(5));
  expect_realtime(robot, "robot_agent");
  expect_realtime(hmi, "hmi_agent");
  const auto robot_rc = robot.wait(60);
  const auto hmi_rc = hmi.wait(60);
  stress.signal(SIGTERM);
  stress.wait(10);
  ASSERT_TRUE(hmi_rc && robot_rc) << "an agent did not stop";
  ASSERT_EQ(*hmi_rc, 0) << hmi.stderr_text();
  ASSERT_EQ(*robot_rc, 0) << robot.stderr_text();
  EXPECT_EQ(robot.stderr_text().find("refused"), std::string::npos) << robot.stderr_text();
  EXPECT_EQ(hmi.stderr_text().find("refused"), std::string::npos) << hmi.stderr_text();

  const YAML::Node r = YAML::LoadFile(dir + "/robot.yaml")["robot_agent"];
  const YAML::Node h = YAML::LoadFile(dir + "/hmi.yaml")["hmi_agent"];
  bool teleoperated = false;
  for (const auto& tr : r["safety"]["transitions"]) {
    const auto state = tr["state"].as<std::string>();
    EXPECT_NE(state, "SAFE_STOP") << "at " << tr["t_s"].as<double>()
                                  << " s: " << tr["reason"].as<std::string>();
    EXPECT_NE(state, "DEGRADED") << "at " << tr["t_s"].as<double>()
                                 << " s: " << tr["reason"].as<std::string>();
    teleoperated = teleoperated || state == "TELEOPERATED";
  }
  EXPECT_TRUE(teleoperated) << "the robot was never teleoperated";

  // Zero command loss: every command of the session between the first and the highest seq
  // the robot saw arrived (HMI's view of RobotState's counters, and the robot's monitor).
  const auto first = h["commands"]["robot_first_seq"].as<std::uint64_t>();
  const auto highest = h["commands"]["robot_highest_seq"].as<std::uint64_t>();
  const auto received = h["commands"]["robot_received_unique"].as<std::uint64_t>();
  ASSERT_GT(first, 0U) << "no RobotState echoed the HMI's session";
  EXPECT_GE(highest - first + 1, 25000U) << "under 25 s of commands";
  EXPECT_EQ(received, highest - first + 1) << "seq " << first << ".." << highest;
  EXPECT_EQ(r["link"]["lost"].as<std::uint64_t>(), 0U);

  const YAML::Node age = r["link"]["age_at_use_total"];
  const YAML::Node one_way = r["link"]["one_way_total"];
  ASSERT_TRUE(age["valid"].as<bool>());
  std::cout << "command age at use: p50 " << age["p50_ms"].as<double>() << " ms, p99 "
            << age["p99_ms"].as<double>() << " ms, p99.9 " << age["p999_ms"].as<double>()
            << " ms, max " << age["max_ms"].as<double>() << " ms (count "
            << age["count"].as<std::uint64_t>() << "); command one-way p99.9 "
            << one_way["p999_ms"].as<double>() << " ms, max " << one_way["max_ms"].as<double>()
            << " ms; robot loop "
            << "lateness p99 " << r["loop"]["lateness_us_p99"].as<double>() << " us, overruns "
            << r["loop"]["overruns"].as<std::uint64_t>() << "\n";
  ::testing::Test::RecordProperty("command_age_max_ms", std::to_string(age["max_ms"].as<double>()));
  ::testing::Test::RecordProperty("command_age_p999_ms",
                                  std::to_string(age["p999_ms"].as<double>()));
  EXPECT_LT(age["p999_ms"].as<double>(), 20.0);
  EXPECT_LT(age["max_ms"].as<double>(), kCommandStaleMs);
}

}  // namespace
