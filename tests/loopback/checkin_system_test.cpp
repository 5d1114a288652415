// Whole-system tests of issue 14's robot-side rules, both agents (or the robot and the test's
// own HMI) as processes over real Fast DDS, the simulated robot in lock-step:
//   - e-stop check-in: an operator whose OperatorControl heartbeat stops (its commands still
//     flowing) is safe-stopped within operator_checkin_timeout_s plus one robot period; the
//     real HMI checks in at its operator.checkin_period_s (20 Hz);
//   - the latch store fails safe: a missing latch file starts e-stopped, a store that
//     cannot be written refuses arming (the robot keeps balancing);
//   - balancing on an operator's enable only (balance_start: operator_enable).
#include <satyrr_msgs/RobotState.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "satyrr/msg_names/msg_names.hpp"
#include "satyrr/robot/persistence/estop_latch_store.hpp"
#include "system_fixture.hpp"

namespace satyrr::testing {
namespace {

namespace msg = satyrr::wire;
using std::chrono::milliseconds;

constexpr std::uint32_t kTeleop = msg::SAFETY_STATE_TELEOPERATED;
constexpr double kCheckinTimeoutS =
    0.5;  // safety.operator_checkin_timeout_s (deploy/config/robot.yaml)
constexpr double kRobotPeriodS = 1.0 / 833.0;  // loop.rate_hz
// RobotState's way to the observer and the scheduling of three processes on a shared machine.
constexpr double kDeliveryS = 0.05;

std::string reason_of(const RobotStateRecord& r) { return msg_names::safety_reason_name(r.reason); }

bool reached(const YAML::Node& robot, const std::string& state) {
  for (const auto& tr : robot["safety"]["transitions"]) {
    if (tr["state"].as<std::string>() == state) return true;
  }
  return false;
}

TEST(
    CheckinSystem,
    when_the_operator_stops_checking_in_expect_safe_stop_within_the_timeout_plus_one_robot_period) {
  SystemFixture sys(SATYRR_TEST_DOMAIN_ID);
  auto robot = sys.start_robot();
  ASSERT_GE(sys.wait_state(msg::SAFETY_STATE_BALANCING, 20.0).t_s, 0.0)
      << "the robot never balanced";
  DdsObserver& hmi = sys.observer();  // the test's own HMI: commands at 1 kHz, check-in every 50 ms
  msg::TeleopCommand cmd;
  cmd.header().session_id(0xC4EC1);
  cmd.mode(msg::COMMAND_MODE_VELOCITY);
  std::uint32_t seq = 0;
  auto send = [&](double v, bool arm, int n) { hmi.publish_commands(cmd, seq, v, arm, n); };
  const double t0 = hmi.now_s();
  while (hmi.now_s() - t0 < 8.0) {
    send(0.0, false, 20);
    const auto states = hmi.robot_states();
    if (!states.empty() && states.back().echo_session_id == cmd.header().session_id()) break;
  }
  send(0.0, false, 300);
  const double arm_t = hmi.now_s();
  send(0.0, true, 200);
  send(0.0, false, 100);
  const auto armed = hmi.wait_robot(
      [&](const RobotStateRecord& r) { return r.t_s > arm_t && r.state == kTeleop; }, 1.0);
  ASSERT_GE(armed.t_s, 0.0) << "the test's HMI could not arm: "
                            << reason_of(hmi.robot_states().back());
  send(0.3, false, 1000);  // driving, checked in: no stop

  hmi.set_checking_in(false);
  const double last_checkin = hmi.last_checkin_s();
  send(0.3, false, 1500);  // the commands keep flowing, only the check-in has stopped
  RobotStateRecord stop;
  stop.t_s = -1.0;
  for (const auto& r : hmi.robot_states()) {
    if (r.t_s < armed.t_s) continue;
    if (r.state != kTeleop && r.t_s < last_checkin + kCheckinTimeoutS - 0.01) {
      ADD_FAILURE() << "left TELEOPERATED before the check-in timeout: state " << r.state << " ("
                    << reason_of(r) << ") at " << r.t_s - last_checkin
                    << " s after the last check-in";
      break;
    }
    if (r.t_s > last_checkin && r.state == msg::SAFETY_STATE_SAFE_STOP) {
      stop = r;
      break;
    }
  }
  ASSERT_GE(stop.t_s, 0.0) << "no SAFE_STOP after the check-in stopped";
  EXPECT_EQ(stop.reason, msg::SAFETY_REASON_OPERATOR_CHECKIN_LOST) << reason_of(stop);
  const double after_s = stop.t_s - last_checkin;
  std::fprintf(stderr,
               "checkin_system_test: SAFE_STOP %.4f s after the last check-in (timeout %.3f s)\n",
               after_s, kCheckinTimeoutS);
  EXPECT_GE(after_s, kCheckinTimeoutS - 0.005);
  EXPECT_LE(after_s, kCheckinTimeoutS + kRobotPeriodS + kDeliveryS)
      << "later than the timeout plus one period";

  // Checking in again does not resume driving: a fresh arm does.
  hmi.set_checking_in(true);
  send(0.0, false, 1500);
  EXPECT_EQ(hmi.robot_states().back().state, msg::SAFETY_STATE_SAFE_STOP)
      << "driving again without an arm";
  const double rearm_t = hmi.now_s();
  send(0.0, true, 200);
  send(0.0, false, 100);
  EXPECT_GE(
      hmi.wait_robot(
             [&](const RobotStateRecord& r) { return r.t_s > rearm_t && r.state == kTeleop; }, 1.0)
          .t_s,
      0.0)
      << "a fresh arm after checking in again did not drive";
  robot->signal(SIGTERM);
  EXPECT_EQ(robot->wait(15), 0) << robot->stderr_text();
}

TEST(CheckinSystem, when_the_hmi_drives_expect_its_operator_control_at_20_hz_and_no_checkin_stop) {
  SystemFixture sys(SATYRR_TEST_DOMAIN_ID + 1);
  auto robot = sys.start_robot({"--duration", "11"});
  auto args = SystemFixture::scripted_speed(0.3);
  args.insert(args.end(), {"--duration", "9"});
  auto hmi = sys.start_hmi(args);
  const auto hmi_rc = hmi->wait(30);
  const auto robot_rc = robot->wait(30);
  ASSERT_TRUE(hmi_rc && robot_rc);
  ASSERT_EQ(*hmi_rc, 0) << hmi->stderr_text();
  ASSERT_EQ(*robot_rc, 0) << robot->stderr_text();
  const YAML::Node h = YAML::LoadFile(sys.dir() + "/hmi_summary.yaml")["hmi_agent"];
  const YAML::Node r = YAML::LoadFile(sys.dir() + "/robot_summary.yaml")["robot_agent"];
  const auto sent = h["operator_control"]["sent"].as<std::uint64_t>();
  const auto received = r["commands"]["operator_controls_received"].as<std::uint64_t>();
  std::fprintf(stderr, "checkin_system_test: OperatorControl sent %llu in 9 s, received %llu\n",
               static_cast<unsigned long long>(sent), static_cast<unsigned long long>(received));
  EXPECT_DOUBLE_EQ(h["operator_control"]["checkin_period_s"].as<double>(), 0.05);
  EXPECT_GE(sent, 150U)
      << "fewer than ~17 OperatorControl per second (20 Hz expected, at least 10 Hz)";
  EXPECT_GE(received, 140U);
  EXPECT_TRUE(reached(r, "TELEOPERATED"));
  for (const auto& tr : r["safety"]["transitions"]) {
    EXPECT_NE(tr["reason"].as<std::string>(), "operator check-in lost")
        << "a live HMI's check-in timed out";
  }
}

TEST(CheckinSystem,
     when_the_latch_file_is_missing_and_required_expect_estopped_not_armed_until_the_local_reset) {
  SystemFixture sys(SATYRR_TEST_DOMAIN_ID + 2);
  const std::string estop_file = sys.dir() + "/estop";
  ASSERT_FALSE(std::filesystem::exists(sys.dir() + "/estop_latch"));
  auto robot = sys.start_robot({"--set", "safety.latch_store_required=true", "--set",
                                "devices.local_estop_file=" + estop_file});
  auto hmi = sys.start_hmi(SystemFixture::scripted_speed(0.3));  // arms by itself whenever it can
  const auto first = sys.observer().wait_robot([](const RobotStateRecord&) { return true; }, 20.0);
  ASSERT_GE(first.t_s, 0.0);
  EXPECT_EQ(first.state, msg::SAFETY_STATE_ESTOPPED);
  EXPECT_EQ(first.reason, msg::SAFETY_REASON_LATCH_STORE_MISSING) << reason_of(first);
  std::this_thread::sleep_for(milliseconds(4000));
  for (const auto& r : sys.observer().robot_states()) {
    EXPECT_EQ(r.state, msg::SAFETY_STATE_ESTOPPED)
        << "left ESTOPPED without a reset (" << reason_of(r) << ")";
  }
  // The latched start was written: the store exists now and says latched (local).
  const auto stored = robot::persistence::FileEstopLatchStore(sys.dir() + "/estop_latch").load();
  EXPECT_EQ(stored.status, robot::persistence::LatchLoadStatus::kOk);
  EXPECT_TRUE(stored.latch.local);
  const double reset_t = sys.observer().now_s();
  { std::ofstream(estop_file + ".reset") << "\n"; }
  EXPECT_GE(
      sys.observer()
          .wait_robot(
              [&](const RobotStateRecord& r) { return r.t_s > reset_t && r.state == kTeleop; },
              15.0)
          .t_s,
      0.0)
      << "the local reset did not release the robot";
  hmi->signal(SIGTERM);
  EXPECT_EQ(hmi->wait(10), 0);
  robot->signal(SIGTERM);
  EXPECT_EQ(robot->wait(15), 0) << robot->stderr_text();
}

TEST(
    CheckinSystem,
    when_the_latch_store_cannot_be_written_expect_balancing_not_armed_with_the_reason_then_armed_once_it_can) {
  SystemFixture sys(SATYRR_TEST_DOMAIN_ID + 3);
  const std::string latch = sys.dir() + "/estop_latch";
  ASSERT_TRUE(robot::persistence::FileEstopLatchStore(latch).save({}, nullptr));
  // A directory where the store writes its temporary file: every save fails (as root, a
  // chmod would not stop it), the valid unlatched file stays readable.
  std::filesystem::create_directories(latch + ".tmp");
  const std::vector<std::string> required = {"--set", "safety.latch_store_required=true"};
  auto robot = sys.start_robot(required, "robot1");
  auto hmi = sys.start_hmi(SystemFixture::scripted_speed(0.3));
  ASSERT_GE(sys.wait_state(msg::SAFETY_STATE_BALANCING, 20.0).t_s, 0.0)
      << "not balancing: a failed save must not stop it";
  std::this_thread::sleep_for(milliseconds(4000));
  for (const auto& r : sys.observer().robot_states()) {
    EXPECT_NE(r.state, kTeleop) << "armed although the e-stop latch cannot be saved";
    EXPECT_NE(r.state, msg::SAFETY_STATE_ESTOPPED);
  }
  EXPECT_FALSE(sys.observer().robot_states().back().motors_damped)
      << "a failed save damped a balancing robot";
  robot->signal(SIGTERM);
  ASSERT_EQ(robot->wait(15), 0) << robot->stderr_text();
  const YAML::Node r = YAML::LoadFile(sys.dir() + "/robot1_summary.yaml")["robot_agent"]["safety"];
  EXPECT_EQ(r["state"].as<std::string>(), "BALANCING");
  EXPECT_EQ(r["command_status"].as<std::string>(), "e-stop latch cannot be saved");
  EXPECT_NE(robot->stderr_text().find("cannot save the e-stop latch"), std::string::npos)
      << robot->stderr_text();

  // The store writable again: the same HMI arms the next run.
  std::filesystem::remove(latch + ".tmp");
  const double restart_t = sys.observer().now_s();
  auto robot2 = sys.start_robot(required, "robot2");
  EXPECT_GE(
      sys.observer()
          .wait_robot(
              [&](const RobotStateRecord& s) { return s.t_s > restart_t && s.state == kTeleop; },
              20.0)
          .t_s,
      0.0)
      << "not armed with a writable store";
  hmi->signal(SIGTERM);
  EXPECT_EQ(hmi->wait(10), 0);
  robot2->signal(SIGTERM);
  EXPECT_EQ(robot2->wait(15), 0) << robot2->stderr_text();
}

TEST(CheckinSystem,
     when_balancing_needs_the_operators_enable_expect_idle_damped_until_the_hmi_says_enable) {
  SystemFixture sys(SATYRR_TEST_DOMAIN_ID + 4);
  auto robot = sys.start_robot({"--set", "safety.balance_start=operator_enable"});
  auto args = SystemFixture::scripted_speed(0.3);
  args.insert(args.end(), {"--set", "operator.fifo=" + sys.fifo("hmi")});
  auto hmi = sys.start_hmi(args);
  ASSERT_GE(sys.observer().wait_hmi([](const HmiStateRecord& h) { return h.link_up; }, 20.0).t_s,
            0.0);
  std::this_thread::sleep_for(milliseconds(3000));
  for (const auto& r : sys.observer().robot_states()) {
    EXPECT_EQ(r.state, msg::SAFETY_STATE_IDLE)
        << "balancing started without the operator (" << reason_of(r) << ")";
    EXPECT_TRUE(r.motors_damped);
  }
  const double enable_t = sys.observer().now_s();
  SystemFixture::say(sys.fifo("hmi"), "enable");
  const auto balancing = sys.observer().wait_robot(
      [&](const RobotStateRecord& r) {
        return r.t_s > enable_t && r.state == msg::SAFETY_STATE_BALANCING;
      },
      5.0);
  ASSERT_GE(balancing.t_s, 0.0) << "the operator's enable did not start balancing";
  EXPECT_EQ(balancing.reason, msg::SAFETY_REASON_OPERATOR_ENABLE) << reason_of(balancing);
  EXPECT_GE(sys.observer()
                .wait_robot(
                    [&](const RobotStateRecord& r) {
                      return r.t_s > balancing.t_s && r.state == kTeleop;
                    },
                    10.0)
                .t_s,
            0.0)
      << "not armed after the enable";
  hmi->signal(SIGTERM);
  EXPECT_EQ(hmi->wait(10), 0);
  robot->signal(SIGTERM);
  EXPECT_EQ(robot->wait(15), 0) << robot->stderr_text();
}

}  // namespace
}  // namespace satyrr::testing
