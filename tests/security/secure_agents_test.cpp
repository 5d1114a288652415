// Issue 14, DDS Security: both agents as processes with certificates made by
// deploy/security/satyrr-pki in the test's temp folder (a lab CA with robot, hmi and monitor
// identities, and a second lab's CA). With security on:
//  - robot and HMI discover each other and teleoperate (the simulated operator drives to its mark);
//  - a "monitor" identity reads RobotState, but its TeleopCommand DataWriter is refused;
//  - a plain Fast DDS participant (no security) on the same domain matches nothing: its
//    arming and driving commands never reach the robot (while the same attack arms and
//    drives a robot without DDS Security);
//  - a participant with a certificate of another CA is refused authentication: its commands
//    never reach the robot either;
//  - what a full-protocol attacker could do without DDS Security (robot_agent/safety
//    SAFETY.md, "Control authority"): start a new session once the HMI went silent, reset an
//    e-stop latch whose session is gone. An authenticated participant without an HMI identity
//    (the monitor) can do neither: its TeleopCommand and OperatorControl writers are refused.
//    An HMI identity's explicit reset does clear the orphaned latch (positive control).
#include <gtest/gtest.h>
#include <satyrr_msgs/OperatorControl.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <satyrr_msgs/wire.hpp>
#include <string>
#include <thread>
#include <vector>

#include "satyrr/testing/dds_observer.hpp"
#include "satyrr/testing/process.hpp"

namespace {

using satyrr::testing::ChildProcess;
using satyrr::testing::DdsObserver;
using satyrr::testing::RobotStateRecord;
namespace msg = satyrr::wire;

// Runs satyrr-pki with `args`; fails the test on a non-zero status.
void pki(const std::string& log_dir, const std::vector<std::string>& args) {
  ChildProcess p(
      "/bin/bash",
      [&] {
        std::vector<std::string> a = {SATYRR_PKI};
        a.insert(a.end(), args.begin(), args.end());
        return a;
      }(),
      log_dir + "/pki");
  const auto rc = p.wait(60);
  ASSERT_TRUE(rc.has_value()) << "satyrr-pki did not finish";
  ASSERT_EQ(*rc, 0) << p.stderr_text();
}

satyrr::dds::SecurityConfig bundle(const std::string& dir) {
  satyrr::dds::SecurityConfig s;
  s.enabled = true;
  s.identity_ca = dir + "/identity_ca.pem";
  s.identity_certificate = dir + "/identity.pem";
  s.private_key = dir + "/identity.key";
  s.identity_crl = dir + "/crl.pem";
  s.permissions_ca = dir + "/permissions_ca.pem";
  s.governance = dir + "/governance.p7s";
  s.permissions = dir + "/permissions.p7s";
  return s;
}

class SecureAgents : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = satyrr::testing::make_temp_dir("security");
    const std::string lab = dir_ + "/lab", other = dir_ + "/other_lab";
    pki(dir_, {"-d", lab, "init"});
    for (const char* role : {"robot", "hmi", "monitor"}) {
      pki(dir_, {"-d", lab, "host", role, "localhost"});
      pki(dir_, {"-d", lab, "export", role, "localhost", dir_ + "/" + role});
    }
    // An HMI identity for robot alpha only (issue 25 item 6: per-robot grants).
    pki(dir_, {"-d", lab, "host", "hmi", "alpha-hmi", "--robot", "alpha"});
    pki(dir_, {"-d", lab, "export", "hmi", "alpha-hmi", dir_ + "/alpha_hmi"});
    pki(dir_, {"-d", other, "init", "--org", "Other Lab"});
    pki(dir_, {"-d", other, "host", "hmi", "localhost"});
    pki(dir_, {"-d", other, "export", "hmi", "localhost", dir_ + "/other_hmi"});
  }

  static std::vector<std::string> secure(const std::string& role) {
    return {"--set", "security.enabled=true", "--set", "security.dir=" + dir_ + "/" + role};
  }
  std::unique_ptr<ChildProcess> robot(int domain, const std::string& tag, double duration_s,
                                      const std::vector<std::string>& extra) {
    std::vector<std::string> a = {"-c",
                                  SATYRR_CONFIG_DIR "/robot.yaml",
                                  "--domain-id",
                                  std::to_string(domain),
                                  "-q",
                                  "--duration",
                                  std::to_string(duration_s),
                                  "--state-dir",
                                  dir_ + "/" + tag,
                                  "--summary-file",
                                  dir_ + "/" + tag + "_robot.yaml"};
    a.insert(a.end(), extra.begin(), extra.end());
    std::filesystem::create_directories(dir_ + "/" + tag);
    return std::make_unique<ChildProcess>(SATYRR_ROBOT_AGENT, a, dir_ + "/" + tag + "_robot");
  }
  std::unique_ptr<ChildProcess> hmi(int domain, const std::string& tag, double duration_s,
                                    const std::vector<std::string>& extra) {
    std::vector<std::string> a = {"-c",
                                  SATYRR_CONFIG_DIR "/hmi.yaml",
                                  "--domain-id",
                                  std::to_string(domain),
                                  "-q",
                                  "--duration",
                                  std::to_string(duration_s),
                                  "--summary-file",
                                  dir_ + "/" + tag + "_hmi.yaml"};
    a.insert(a.end(), extra.begin(), extra.end());
    return std::make_unique<ChildProcess>(SATYRR_HMI_AGENT, a, dir_ + "/" + tag + "_hmi");
  }
  static YAML::Node summary(const std::string& tag, const std::string& agent) {
    return YAML::LoadFile(dir_ + "/" + tag + "_" + agent + ".yaml")[agent + "_agent"];
  }
  static void expect_exit_0(ChildProcess& p, const char* who) {
    const auto rc = p.wait(40);
    ASSERT_TRUE(rc.has_value()) << who << " did not stop";
    ASSERT_EQ(*rc, 0) << who << ": " << p.stderr_text();
  }

  static std::string dir_;
};
std::string SecureAgents::dir_;

// A third party's HMI: for `duration_s`, cycles a fresh session's arm edge (near-zero
// command, arm low, high, low) and then 1 m/s forward, at 1 kHz.
void attack(DdsObserver& attacker, double duration_s) {
  msg::TeleopCommand cmd;
  cmd.header().session_id(0xA77AC4);
  cmd.mode(msg::COMMAND_MODE_VELOCITY);
  std::uint32_t seq = 0;
  auto send = [&](double v, bool arm, int n) { attacker.publish_commands(cmd, seq, v, arm, n); };
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(duration_s);
  while (std::chrono::steady_clock::now() < end) {
    send(0.0, false, 1200);
    send(0.0, true, 200);
    send(0.0, false, 100);
    send(1.0, false, 1500);
  }
}

bool reached(const YAML::Node& robot, const std::string& state) {
  for (const auto& tr : robot["safety"]["transitions"]) {
    if (tr["state"].as<std::string>() == state) return true;
  }
  return false;
}

TEST_F(SecureAgents,
       when_both_agents_have_certificates_expect_they_teleoperate_and_a_monitor_only_reads) {
  const int domain = SATYRR_TEST_DOMAIN_ID;
  auto make_monitor = [&] {
    return std::make_unique<DdsObserver>(domain, SATYRR_PROFILES_FILE, bundle(dir_ + "/monitor"),
                                         6);
  };
  auto monitor_ptr = make_monitor();
  EXPECT_TRUE(monitor_ptr->command_writer_refused())
      << "the monitor identity was allowed a TeleopCommand writer";
  auto r = robot(domain, "teleop", 24, secure("robot"));
  auto h = hmi(domain, "teleop", 20, secure("hmi"));
  const auto teleoperated = [](const RobotStateRecord& s) {
    return s.state == msg::SAFETY_STATE_TELEOPERATED;
  };
  RobotStateRecord teleop = monitor_ptr->wait_robot(teleoperated, 10.0);
  if (teleop.t_s < 0.0 && monitor_ptr->robot_states().empty()) {
    // Seen once in five runs (Fast DDS 2.9.1): the monitor's authentication handshake with
    // the robot never completed and no error was logged. What this test asks of the monitor
    // identity is what its permissions allow, so a fresh participant tries once more; the
    // agents' own pairing is asserted below without a second chance.
    std::fprintf(stderr,
                 "secure_agents_test: the monitor read nothing in 10 s (handshake not completed); "
                 "a fresh monitor\n");
    monitor_ptr = make_monitor();
    EXPECT_TRUE(monitor_ptr->command_writer_refused());
    teleop = monitor_ptr->wait_robot(teleoperated, 8.0);
  }
  DdsObserver& monitor = *monitor_ptr;
  EXPECT_GE(teleop.t_s, 0.0) << "the monitor never read a TELEOPERATED RobotState";
  expect_exit_0(*h, "hmi_agent");
  expect_exit_0(*r, "robot_agent");

  const YAML::Node rs = summary("teleop", "robot"), hs = summary("teleop", "hmi");
  EXPECT_TRUE(rs["security"]["enabled"].as<bool>());
  EXPECT_TRUE(hs["security"]["enabled"].as<bool>());
  EXPECT_EQ(rs["commands"]["session_id"].as<std::uint64_t>(), hs["session_id"].as<std::uint64_t>());
  EXPECT_GT(rs["commands"]["used_by_loop"].as<std::uint64_t>(), 5000U);
  EXPECT_GT(hs["robot_states_received"].as<std::uint64_t>(), 5000U);
  EXPECT_TRUE(reached(rs, "TELEOPERATED"));
  // The simulated operator drives to its 4 m mark.
  EXPECT_GT(rs["balance"]["distance_m"].as<double>(), 3.0);
  EXPECT_FALSE(rs["balance"]["fell"].as<bool>());
  double max_x = 0.0;
  for (const auto& s : monitor.robot_states()) max_x = std::max(max_x, s.position_m);
  EXPECT_GT(max_x, 3.0) << "the monitor did not read the drive in RobotState";
  EXPECT_EQ(monitor.command_writer_matches(), 0);
}

TEST_F(SecureAgents,
       when_a_participant_without_security_commands_expect_nothing_reaches_the_robot) {
  const int domain = SATYRR_TEST_DOMAIN_ID + 1;
  // The attack works against a robot without DDS Security (so the check below can fail).
  {
    DdsObserver attacker(domain, SATYRR_PROFILES_FILE, satyrr::dds::SecurityConfig{}, 7);
    auto r = robot(domain, "plain_control", 16, {});
    std::this_thread::sleep_for(std::chrono::seconds(3));
    attack(attacker, 10.0);
    expect_exit_0(*r, "robot_agent");
    const YAML::Node rs = summary("plain_control", "robot");
    ASSERT_TRUE(reached(rs, "TELEOPERATED"))
        << "the attack did not arm a robot without DDS Security";
    EXPECT_GT(rs["commands"]["received_unique"].as<std::uint64_t>(), 1000U);
    EXPECT_FALSE(attacker.robot_states().empty());
  }
  DdsObserver attacker(domain, SATYRR_PROFILES_FILE, satyrr::dds::SecurityConfig{}, 7);
  auto r = robot(domain, "plain_attack", 16, secure("robot"));
  std::this_thread::sleep_for(std::chrono::seconds(3));
  attack(attacker, 10.0);
  EXPECT_EQ(attacker.command_writer_matches(), 0)
      << "the robot's command reader matched an unauthenticated writer";
  EXPECT_EQ(attacker.robot_state_reader_matches(), 0);
  EXPECT_TRUE(attacker.robot_states().empty()) << "an unauthenticated reader got RobotState";
  expect_exit_0(*r, "robot_agent");
  const YAML::Node rs = summary("plain_attack", "robot");
  EXPECT_EQ(rs["commands"]["received_unique"].as<std::uint64_t>(), 0U);
  EXPECT_EQ(rs["link"]["foreign_session"].as<std::uint64_t>(), 0U);
  EXPECT_FALSE(reached(rs, "TELEOPERATED"));
  EXPECT_LT(std::abs(rs["balance"]["distance_m"].as<double>()), 0.05);
}

TEST_F(SecureAgents,
       when_an_hmi_identity_of_robot_alpha_names_robot_beta_expect_its_writers_refused_locally) {
  const int domain = SATYRR_TEST_DOMAIN_ID + 4;
  // Its own robot: it starts (and runs its short duration).
  auto own = hmi(domain, "alpha_hmi_alpha", 2,
                 {"--set", "security.enabled=true", "--set", "security.dir=" + dir_ + "/alpha_hmi",
                  "--set", "dds.robot_name=alpha"});
  expect_exit_0(*own, "hmi_agent for alpha");
  // beta's topics: the local permission check refuses creating them, a setup error (exit 1).
  auto other = hmi(domain, "alpha_hmi_beta", 2,
                   {"--set", "security.enabled=true", "--set",
                    "security.dir=" + dir_ + "/alpha_hmi", "--set", "dds.robot_name=beta"});
  const auto rc = other->wait(40);
  ASSERT_TRUE(rc.has_value()) << "hmi_agent for beta did not stop";
  EXPECT_EQ(*rc, 1) << other->stderr_text();
  const std::string err = other->stderr_text();
  std::printf("alpha's HMI identity naming beta: %s\n", err.c_str());
  // The first endpoint it makes is refused: beta's hello reader or one of beta's wire topics.
  EXPECT_TRUE(err.find("of topic satyrr/hello/beta ") != std::string::npos ||
              err.find("of topic rt/beta/") != std::string::npos)
      << err;
  EXPECT_NE(err.find("permissions"), std::string::npos) << err;
}

TEST_F(SecureAgents, when_a_participant_has_a_certificate_of_another_ca_expect_it_is_refused) {
  const int domain = SATYRR_TEST_DOMAIN_ID + 2;
  // Valid in its own lab: an HMI identity whose permissions allow TeleopCommand.
  DdsObserver attacker(domain, SATYRR_PROFILES_FILE, bundle(dir_ + "/other_hmi"), 7);
  ASSERT_FALSE(attacker.command_writer_refused());
  auto r = robot(domain, "other_ca", 16, secure("robot"));
  std::this_thread::sleep_for(std::chrono::seconds(3));
  attack(attacker, 10.0);
  EXPECT_EQ(attacker.command_writer_matches(), 0);
  EXPECT_TRUE(attacker.robot_states().empty());
  expect_exit_0(*r, "robot_agent");
  const YAML::Node rs = summary("other_ca", "robot");
  EXPECT_EQ(rs["commands"]["received_unique"].as<std::uint64_t>(), 0U);
  EXPECT_FALSE(reached(rs, "TELEOPERATED"));
  EXPECT_LT(std::abs(rs["balance"]["distance_m"].as<double>()), 0.05);
  // The handshake was tried and failed (not merely never discovered). Which side sees the
  // failure depends on which one verifies first (the GUID order), so: either side.
  EXPECT_GE(rs["security"]["unauthenticated_participants"].as<std::uint64_t>() +
                attacker.unauthenticated_participants(),
            1U)
      << "neither side counted a failed authentication";
}

TEST_F(SecureAgents,
       when_the_hmi_is_gone_expect_an_attacker_without_an_hmi_identity_neither_drives_nor_resets) {
  const int domain = SATYRR_SECURE_AUTHORITY_DOMAIN_ID;
  const std::string tag = "authority";
  auto make_monitor = [&] {
    return std::make_unique<DdsObserver>(domain, SATYRR_PROFILES_FILE, bundle(dir_ + "/monitor"),
                                         6);
  };
  auto monitor_ptr = make_monitor();
  auto r = robot(domain, tag, 120, secure("robot"));
  const auto fifo = [&](const std::string& name) {
    return dir_ + "/" + tag + "_" + name + ".fifo";
  };
  const auto say = [&](const std::string& name, const char* word) {
    std::ofstream(fifo(name)) << word << "\n";
  };
  const auto start_hmi = [&](const std::string& name) {
    auto extra = secure("hmi");
    extra.insert(extra.end(), {"--set", "input=scripted", "--set",
                               "script.points=[{t_s: 0, forward_velocity_mps: 0.0}]", "--set",
                               "operator.fifo=" + fifo(name)});
    return hmi(domain, tag + "_" + name, 120, extra);
  };
  const auto teleop_by = [&](std::uint64_t not_session) {
    return [not_session](const RobotStateRecord& s) {
      return s.state == msg::SAFETY_STATE_TELEOPERATED && s.controller_session_id != 0 &&
             s.controller_session_id != not_session;
    };
  };
  // 1. The HMI drives, then dies: the attacker's new session must not take control.
  auto h1 = start_hmi("hmi1");
  RobotStateRecord first = monitor_ptr->wait_robot(teleop_by(0), 30.0);
  if (first.t_s < 0.0 && monitor_ptr->robot_states().empty()) {
    // As in the first test: the monitor's handshake with the robot may never complete
    // (Fast DDS 2.9.1); a fresh monitor once.
    std::fprintf(stderr, "secure_agents_test: the monitor read nothing; a fresh monitor\n");
    monitor_ptr = make_monitor();
    first = monitor_ptr->wait_robot(teleop_by(0), 15.0);
  }
  DdsObserver& monitor = *monitor_ptr;
  ASSERT_GE(first.t_s, 0.0) << "the secure HMI never armed (or the monitor read nothing)";
  h1->signal(SIGKILL);
  h1->wait(5);
  const double t_kill = monitor.now_s();
  attack(monitor, 6.0);
  EXPECT_TRUE(monitor.command_writer_refused());
  for (const auto& s : monitor.robot_states()) {
    if (s.t_s > t_kill) {
      EXPECT_FALSE(teleop_by(first.controller_session_id)(s)) << "another session took control";
    }
  }
  // 2. A new HMI latches an e-stop and dies: the attacker's resets are refused by permissions.
  auto h2 = start_hmi("hmi2");
  const auto second = monitor.wait_robot(teleop_by(first.controller_session_id), 40.0);
  ASSERT_GE(second.t_s, 0.0) << "the second HMI never armed";
  say("hmi2", "estop");
  ASSERT_GE(monitor
                .wait_robot(
                    [&](const RobotStateRecord& s) {
                      return s.t_s > second.t_s && s.state == msg::SAFETY_STATE_ESTOPPED;
                    },
                    5.0)
                .t_s,
            0.0);
  h2->signal(SIGKILL);
  h2->wait(5);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // the latching session is gone
  const double t_forge = monitor.now_s();
  msg::OperatorControl oc;
  oc.header().session_id(0xA77AC4);
  for (std::uint32_t i = 1; i <= 10; ++i) {
    oc.header().seq(i);
    oc.estop_reset_count(i);
    monitor.publish_operator_control(oc);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  EXPECT_TRUE(monitor.operator_control_writer_refused())
      << "the monitor identity was allowed an OperatorControl writer";
  for (const auto& s : monitor.robot_states()) {
    if (s.t_s > t_forge) {
      EXPECT_EQ(s.state, msg::SAFETY_STATE_ESTOPPED)
          << "the orphaned latch was cleared at t " << s.t_s;
    }
  }
  // 3. Positive control: an HMI identity's explicit reset clears the orphaned latch (its first
  //    sample does not).
  auto h3 = start_hmi("hmi3");
  std::this_thread::sleep_for(std::chrono::milliseconds(8000));  // authenticated and heard
  const auto before_reset = monitor.robot_states().back();
  EXPECT_EQ(before_reset.state, msg::SAFETY_STATE_ESTOPPED)
      << "a new HMI's first samples cleared the latch";
  const double t_reset = monitor.now_s();
  say("hmi3", "reset");
  EXPECT_GE(monitor
                .wait_robot(
                    [&](const RobotStateRecord& s) {
                      return s.t_s > t_reset && s.state != msg::SAFETY_STATE_ESTOPPED;
                    },
                    5.0)
                .t_s,
            0.0)
      << "an authenticated HMI's explicit reset did not clear the orphaned latch";
  h3->signal(SIGTERM);
  h3->wait(10);
  r->signal(SIGTERM);
  const auto rc = r->wait(15);
  ASSERT_TRUE(rc.has_value());
  EXPECT_TRUE(*rc == 0 || *rc == 3)
      << "robot_agent exit " << *rc;  // a damped WIP may fall (SAFETY.md)
}

}  // namespace
