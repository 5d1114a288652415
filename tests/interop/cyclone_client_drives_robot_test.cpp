// Interoperability with a client no one here wrote: the real robot_agent (Fast DDS, the
// simulated robot in lock-step) and satyrr_cyclone_client (CycloneDDS's C API, types from
// idlc over idl/) as processes on one DDS domain. One run, several checks: the client reads
// the robot's streams at their rates, the robot receives the client's commands, the client
// arms the robot under its own session, drives it 1 m and stops it, and nothing falls.
// Physical outcomes are asserted, not timings: the plant steps in lock-step with the loop,
// so a loaded machine slows the drive down but does not change where it ends.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "satyrr/testing/process.hpp"

namespace {

using satyrr::testing::ChildProcess;

constexpr double kRobotStateHz = 833.0;  // loop.rate_hz of deploy/config/robot.yaml
constexpr double kLinkStatsHz = 5.0;     // loop.status_rate_hz
constexpr double kRateTolerance = 0.10;  // received rate within 10 % of nominal
constexpr double kLinkStatsTolerance = 0.20;

struct InteropRun {
  std::string dir;
  std::optional<int> client_rc;
  std::optional<int> robot_rc;
  std::string client_log;
  std::string robot_log;
  YAML::Node client;  // cyclone_client summary
  YAML::Node robot;   // robot_agent summary
};

class CycloneClientDrivesRobot : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    run_ = std::make_unique<InteropRun>();
    InteropRun& r = *run_;
    r.dir = satyrr::testing::make_temp_dir("interop");
    const std::string domain = std::to_string(SATYRR_TEST_DOMAIN_ID);
    ChildProcess robot(SATYRR_ROBOT_AGENT,
                       {"-c", SATYRR_CONFIG_DIR "/robot.yaml", "--domain-id", domain, "-q",
                        "--state-dir", r.dir, "--summary-file", r.dir + "/robot.yaml"},
                       r.dir + "/robot");
    // 12 s of holding still after the stop at the latest: the rate windows cover ~10 s.
    ChildProcess client(
        SATYRR_CYCLONE_CLIENT,
        {"--domain-id", domain, "--summary-file", r.dir + "/client.yaml", "--distance-m", "1.0",
         "--speed-mps", "0.4", "--min-run-s", "12", "--timeout-s", "90", "-q"},
        r.dir + "/client");
    r.client_rc = client.wait(120);
    robot.signal(SIGINT);
    r.robot_rc = robot.wait(30);
    r.client_log = client.stdout_text() + client.stderr_text();
    r.robot_log = robot.stderr_text();
    try {
      r.client = YAML::LoadFile(r.dir + "/client.yaml")["cyclone_client"];
      r.robot = YAML::LoadFile(r.dir + "/robot.yaml")["robot_agent"];
    } catch (const YAML::Exception&) {
      // Checked by the tests (no summary: the node stays empty).
      return;
    }
    std::printf(
        "interop run in %s: RobotState %.1f Hz, LinkStats %.2f Hz at the client; robot received %s "
        "commands (seq %s..%s); armed after %s presses; robot at %.3f m, %.3f m/s\n",
        r.dir.c_str(), r.client["streams"]["robot_state"]["received_rate_hz"].as<double>(0.0),
        r.client["streams"]["link_stats"]["received_rate_hz"].as<double>(0.0),
        r.robot["commands"]["received_unique"].as<std::string>("?").c_str(),
        r.robot["commands"]["first_seq"].as<std::string>("?").c_str(),
        r.robot["commands"]["highest_seq"].as<std::string>("?").c_str(),
        r.client["arm_presses"].as<std::string>("?").c_str(),
        r.robot["balance"]["distance_m"].as<double>(0.0),
        r.robot["balance"]["final_velocity_mps"].as<double>(0.0));
  }
  static void TearDownTestSuite() { run_.reset(); }

  void SetUp() override {
    const InteropRun& r = *run_;
    ASSERT_TRUE(r.client_rc.has_value()) << "the client did not finish within 120 s\n"
                                         << r.client_log;
    ASSERT_TRUE(r.robot_rc.has_value()) << "robot_agent did not stop on SIGINT\n" << r.robot_log;
    ASSERT_TRUE(r.client.IsMap()) << "no client summary in " << r.dir << "\n" << r.client_log;
    ASSERT_TRUE(r.robot.IsMap()) << "no robot summary in " << r.dir << "\n" << r.robot_log;
  }

  static const YAML::Node& client() { return run_->client; }
  static const YAML::Node& robot() { return run_->robot; }
  static std::unique_ptr<InteropRun> run_;
};

std::unique_ptr<InteropRun> CycloneClientDrivesRobot::run_;

TEST_F(CycloneClientDrivesRobot,
       when_the_client_runs_expect_it_drove_and_stopped_and_both_exit_cleanly) {
  EXPECT_EQ(client()["outcome"].as<std::string>(), "stopped") << run_->client_log;
  EXPECT_EQ(*run_->client_rc, 0) << run_->client_log;
  EXPECT_EQ(*run_->robot_rc, 0) << run_->robot_log;
}

TEST_F(
    CycloneClientDrivesRobot,
    when_the_robot_publishes_expect_the_client_to_receive_robot_state_at_833_hz_and_link_stats_at_5_hz) {
  const YAML::Node s = client()["streams"]["robot_state"];
  EXPECT_GE(s["rate_window_s"].as<double>(), 8.0);
  EXPECT_NEAR(s["received_rate_hz"].as<double>(), kRobotStateHz, kRobotStateHz * kRateTolerance)
      << s["received"].as<std::uint64_t>() << " RobotState samples, writer at "
      << s["writer_rate_hz"].as<double>() << " Hz";
  const YAML::Node l = client()["streams"]["link_stats"];
  EXPECT_GE(l["rate_window_s"].as<double>(), 8.0);
  EXPECT_NEAR(l["received_rate_hz"].as<double>(), kLinkStatsHz, kLinkStatsHz * kLinkStatsTolerance)
      << l["received"].as<std::uint64_t>() << " LinkStats samples";
}

TEST_F(CycloneClientDrivesRobot,
       when_the_client_publishes_commands_expect_the_robot_to_receive_at_least_98_percent) {
  const YAML::Node c = robot()["commands"];
  EXPECT_EQ(c["session_id"].as<std::uint64_t>(), client()["session_id"].as<std::uint64_t>())
      << "the robot's command stream is not the client's session";
  const auto first = c["first_seq"].as<std::uint64_t>();
  const auto highest = c["highest_seq"].as<std::uint64_t>();
  const auto received = c["received_unique"].as<std::uint64_t>();
  ASSERT_GT(first, 0U) << "the robot received no command of the client";
  const auto span = highest - first + 1;
  EXPECT_GE(span, 5000U) << "the link carried commands for less than ~5 s";
  EXPECT_LE(highest, client()["commands_sent"].as<std::uint64_t>());
  EXPECT_GE(static_cast<double>(received) / static_cast<double>(span), 0.98)
      << received << " of " << span << " commands (seq " << first << ".." << highest << ")";
  EXPECT_GT(c["used_by_loop"].as<std::uint64_t>(), 4000U);
  // The robot's own echo in RobotState says the same to the client.
  EXPECT_GT(client()["robot_saw_commands"]["received"].as<std::uint64_t>(), 0U);
}

TEST_F(CycloneClientDrivesRobot,
       when_the_client_presses_arm_expect_the_robot_teleoperated_under_its_session) {
  EXPECT_TRUE(client()["armed"].as<bool>())
      << "the client never saw TELEOPERATED with itself in control\n"
      << run_->client_log;
  bool armed = false;
  for (const auto& t : robot()["safety"]["transitions"]) {
    if (t["state"].as<std::string>() == "TELEOPERATED" && t["reason"].as<std::string>() == "armed")
      armed = true;
  }
  EXPECT_TRUE(armed) << "no TELEOPERATED (armed) transition in the robot's summary";
  EXPECT_EQ(robot()["safety"]["rejected_foreign_commands"].as<std::uint64_t>(), 0U);
}

TEST_F(
    CycloneClientDrivesRobot,
    when_the_client_drives_1_m_and_stops_expect_the_robot_1_m_forward_standing_still_not_fallen) {
  const YAML::Node b = robot()["balance"];
  EXPECT_GE(b["distance_m"].as<double>(), 1.0) << "robot position at the end";
  EXPECT_LT(std::abs(b["final_velocity_mps"].as<double>()), 0.05);
  EXPECT_FALSE(b["fell"].as<bool>());
  EXPECT_LT(b["max_abs_true_pitch_deg"].as<double>(), 10.0);
  for (const auto& t : robot()["safety"]["transitions"]) {
    const auto state = t["state"].as<std::string>();
    EXPECT_NE(state, "FALLEN");
    EXPECT_NE(state, "FAULTED");
  }
  // The client's own view (RobotState): at least 1 m between arming and the standstill.
  EXPECT_GE(client()["distance_m"].as<double>(), 1.0);
  EXPECT_LT(std::abs(client()["last_velocity_mps"].as<double>()), 0.05);
}

}  // namespace
