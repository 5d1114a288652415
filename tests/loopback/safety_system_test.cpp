// Whole-system safety scenarios: both agents as processes over real Fast DDS, the simulated
// robot in lock-step behind CAN frames and VN-100 packets, observed by the test over DDS.
#include <satyrr_msgs/RobotState.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <thread>

#include "satyrr/msg_names/msg_names.hpp"
#include "system_fixture.hpp"

namespace satyrr::testing {
namespace {

namespace msg = satyrr::wire;
using std::chrono::milliseconds;

constexpr std::uint32_t kTeleop = msg::SAFETY_STATE_TELEOPERATED;
constexpr std::uint32_t kSafeStop = msg::SAFETY_STATE_SAFE_STOP;

TEST(SafetySystem,
     when_hmi_is_killed_at_1_mps_expect_safe_stop_standstill_balanced_and_rearm_needed) {
  SystemFixture sys(SATYRR_TEST_DOMAIN_ID);
  auto robot = sys.start_robot();
  auto hmi = sys.start_hmi(SystemFixture::scripted_speed(1.0));
  const auto driving = sys.observer().wait_robot(
      [](const RobotStateRecord& r) { return r.state == kTeleop && r.velocity_mps > 0.95; }, 20.0);
  ASSERT_GE(driving.t_s, 0.0) << "the robot never drove at 1 m/s";
  const double kill_t = sys.observer().now_s();
  hmi->signal(SIGKILL);
  ASSERT_TRUE(hmi->wait(5).has_value());

  // Safe-stop within the configured deadline (command_stale_s 0.1 s) plus delivery.
  const auto stop = sys.wait_state(kSafeStop, 3.0);
  ASSERT_GE(stop.t_s, 0.0) << "no safe-stop after the HMI died";
  EXPECT_LT(stop.t_s - kill_t, 0.1 + 0.1) << "safe-stop came late";
  // Comes to a standstill: a whole second with |v| < 0.05 m/s within 15 s of the kill (wall time;
  // in lock-step a busy machine slows the simulated time down).
  double still_since = -1.0;
  double settled_at = -1.0;
  const auto settle = sys.observer().wait_robot(
      [&](const RobotStateRecord& r) {
        if (r.t_s <= kill_t) return false;
        if (std::abs(r.velocity_mps) >= 0.05) {
          still_since = -1.0;
          return false;
        }
        if (still_since < 0.0) still_since = r.t_s;
        if (r.t_s - still_since >= 1.0) settled_at = r.t_s;
        return settled_at > 0.0;
      },
      15.0);
  if (settle.t_s < 0.0) {
    std::string trace;
    for (const auto& r : sys.observer().robot_states()) {
      if (r.t_s > kill_t && static_cast<int>((r.t_s - kill_t) * 4) !=
                                static_cast<int>((r.t_s - kill_t - 0.0012) * 4)) {
        trace += " t+" + std::to_string(r.t_s - kill_t).substr(0, 4) + " v " +
                 std::to_string(r.velocity_mps).substr(0, 6) + " s " + std::to_string(r.state);
      }
    }
    FAIL() << "the robot did not come to < 0.05 m/s and stay there:" << trace;
  }
  EXPECT_LT(sys.max_abs_pitch_since(kill_t), 10 * kDeg) << "not balanced during the stop";
  EXPECT_NE(sys.observer().robot_states().back().state, kTeleop);

  // A restarted HMI (no automatic arm) does not drive the robot until the operator arms.
  auto hmi2 = sys.start_hmi(
      [&] {
        auto a = SystemFixture::scripted_speed(0.5);
        a.insert(a.end(), {"--set", "operator.auto_arm=false", "--set",
                           "operator.fifo=" + sys.fifo("hmi2")});
        return a;
      }(),
      "hmi2");
  std::this_thread::sleep_for(milliseconds(3000));
  const double before_arm = sys.observer().now_s();
  for (const auto& r : sys.observer().robot_states()) {
    if (r.t_s > before_arm - 2.0) {
      EXPECT_NE(r.state, kTeleop) << "driving again without an arm";
      EXPECT_LT(std::abs(r.velocity_mps), 0.05);
    }
  }
  SystemFixture::say(sys.fifo("hmi2"), "arm");
  const auto rearmed = sys.observer().wait_robot(
      [&](const RobotStateRecord& r) {
        return r.t_s > before_arm && r.state == kTeleop && r.velocity_mps > 0.3;
      },
      10.0);
  EXPECT_GE(rearmed.t_s, 0.0) << "the restarted HMI could not drive after arming";
  hmi2->signal(SIGTERM);
  EXPECT_EQ(hmi2->wait(10), 0);
  robot->signal(SIGTERM);
  EXPECT_EQ(robot->wait(10), 0) << robot->stderr_text();
}

// Restart is not re-enable (issue 14): a robot agent killed while driving (SIGKILL leaves
// its run marker) starts again ESTOPPED (unclean exit, local latch) and is not driven until
// the local reset, even though the HMI keeps streaming and arming.
TEST(
    SafetySystem,
    when_robot_agent_is_killed_and_restarts_expect_link_down_then_the_new_session_estopped_until_a_local_reset) {
  SystemFixture sys(SATYRR_TEST_DOMAIN_ID + 1);
  const std::string estop_file = sys.dir() + "/estop";
  const std::vector<std::string> local = {"--set", "devices.local_estop_file=" + estop_file};
  auto robot = sys.start_robot(local, "robot1");
  auto hmi = sys.start_hmi(SystemFixture::scripted_speed(0.3));
  ASSERT_GE(sys.observer().wait_hmi([](const HmiStateRecord& h) { return h.link_up; }, 20.0).t_s,
            0.0);
  const auto first = sys.wait_state(kTeleop, 10.0);
  ASSERT_GE(first.t_s, 0.0);
  robot->signal(SIGKILL);
  robot->wait(5);
  const double kill_t = sys.observer().now_s();
  ASSERT_TRUE(std::filesystem::exists(sys.dir() + "/estop_latch.running"))
      << "no run marker left by the killed agent";
  const auto down = sys.observer().wait_hmi(
      [&](const HmiStateRecord& h) { return h.t_s > kill_t && !h.link_up; }, 5.0);
  ASSERT_GE(down.t_s, 0.0) << "the HMI never reported the link down";
  auto robot2 = sys.start_robot(local, "robot2");
  const auto up = sys.observer().wait_hmi(
      [&](const HmiStateRecord& h) { return h.t_s > down.t_s && h.link_up; }, 20.0);
  ASSERT_GE(up.t_s, 0.0) << "the HMI never saw the new robot";
  const auto estopped = sys.observer().wait_robot(
      [&](const RobotStateRecord& r) { return r.t_s > kill_t && r.session_id != first.session_id; },
      10.0);
  ASSERT_GE(estopped.t_s, 0.0) << "no RobotState of the new robot session";
  EXPECT_EQ(estopped.state, msg::SAFETY_STATE_ESTOPPED);
  EXPECT_EQ(estopped.reason, msg::SAFETY_REASON_UNCLEAN_EXIT)
      << msg_names::safety_reason_name(estopped.reason);
  // The HMI (auto_arm) keeps pressing arm: nothing moves for 3 s.
  std::this_thread::sleep_for(milliseconds(3000));
  for (const auto& r : sys.observer().robot_states()) {
    if (r.session_id == estopped.session_id) {
      EXPECT_EQ(r.state, msg::SAFETY_STATE_ESTOPPED)
          << "restarted robot left ESTOPPED without a reset";
      EXPECT_LT(std::abs(r.velocity_mps), 0.05);
    }
  }
  const double reset_t = sys.observer().now_s();
  { std::ofstream(estop_file + ".reset") << "\n"; }
  const auto second = sys.observer().wait_robot(
      [&](const RobotStateRecord& r) {
        return r.t_s > reset_t && r.session_id == estopped.session_id && r.state == kTeleop;
      },
      15.0);
  EXPECT_GE(second.t_s, 0.0)
      << "after the local reset the new robot session was not driven by the same HMI";
  ASSERT_FALSE(hmi->wait(0).has_value()) << "the HMI died";
  hmi->signal(SIGTERM);
  ASSERT_EQ(hmi->wait(10), 0);
  const auto summary = YAML::LoadFile(sys.dir() + "/hmi_summary.yaml")["hmi_agent"]["robot"];
  EXPECT_GE(summary["sessions_seen"].as<int>(), 2);
  robot2->signal(SIGTERM);
  robot2->wait(10);
  EXPECT_FALSE(std::filesystem::exists(sys.dir() + "/estop_latch.running"))
      << "a clean exit left its run marker";
}

TEST(SafetySystem, when_estop_from_hmi_or_local_expect_latched_stop_and_reset_only_by_its_owner) {
  SystemFixture sys(SATYRR_TEST_DOMAIN_ID + 2);
  const std::string estop_file = sys.dir() + "/estop";
  auto robot = sys.start_robot({"--set", "devices.local_estop_file=" + estop_file});
  auto args = SystemFixture::scripted_speed(0.5);
  args.insert(args.end(), {"--set", "operator.fifo=" + sys.fifo("hmi")});
  auto hmi = sys.start_hmi(args);
  ASSERT_GE(
      sys.observer()
          .wait_robot(
              [](const RobotStateRecord& r) { return r.state == kTeleop && r.velocity_mps > 0.4; },
              20.0)
          .t_s,
      0.0);

  SystemFixture::say(sys.fifo("hmi"), "estop");
  const auto stopped = sys.wait_state(msg::SAFETY_STATE_ESTOPPED, 3.0);
  ASSERT_GE(stopped.t_s, 0.0) << "HMI e-stop did not stop the robot";
  const auto damped = sys.observer().wait_robot(
      [&](const RobotStateRecord& r) {
        return r.t_s > stopped.t_s && r.motors_damped && std::abs(r.velocity_mps) < 0.1;
      },
      5.0);
  EXPECT_GE(damped.t_s, 0.0) << "no controlled stop then damping";
  std::this_thread::sleep_for(milliseconds(1000));
  EXPECT_EQ(sys.observer().robot_states().back().state, msg::SAFETY_STATE_ESTOPPED)
      << "the e-stop did not latch";
  SystemFixture::say(sys.fifo("hmi"), "reset");
  const auto released = sys.observer().wait_robot(
      [&](const RobotStateRecord& r) {
        return r.t_s > stopped.t_s + 1.0 && r.state != msg::SAFETY_STATE_ESTOPPED;
      },
      5.0);
  ASSERT_GE(released.t_s, 0.0) << "the HMI reset did not release the HMI e-stop";

  // Local e-stop: the HMI's reset cannot clear it, nor a local reset while the cause persists.
  { std::ofstream(estop_file) << "stop\n"; }
  const auto local = sys.wait_state(msg::SAFETY_STATE_ESTOPPED, 3.0);
  ASSERT_GE(local.t_s, 0.0) << "local e-stop ignored";
  SystemFixture::say(sys.fifo("hmi"), "reset");
  { std::ofstream(estop_file + ".reset") << "\n"; }
  std::this_thread::sleep_for(milliseconds(1500));
  EXPECT_EQ(sys.observer().robot_states().back().state, msg::SAFETY_STATE_ESTOPPED)
      << "reset while the local e-stop is still asserted, or by the HMI";
  std::filesystem::remove(estop_file);
  std::this_thread::sleep_for(milliseconds(500));
  { std::ofstream(estop_file + ".reset") << "\n"; }
  const auto cleared = sys.observer().wait_robot(
      [&](const RobotStateRecord& r) {
        return r.t_s > local.t_s + 2.0 && r.state != msg::SAFETY_STATE_ESTOPPED;
      },
      5.0);
  EXPECT_GE(cleared.t_s, 0.0) << "the local reset did not release the local e-stop";
  hmi->signal(SIGTERM);
  hmi->wait(10);
  robot->signal(SIGTERM);
  // A damped wheeled pendulum falls over after the e-stop (SAFETY.md): exit 0 or 3, never a crash.
  const auto rc = robot->wait(10);
  ASSERT_TRUE(rc.has_value());
  EXPECT_TRUE(*rc == 0 || *rc == 3) << "robot_agent exit " << *rc;
}

TEST(SafetySystem, when_a_second_hmi_joins_expect_it_rejected_until_the_first_session_ends) {
  SystemFixture sys(SATYRR_TEST_DOMAIN_ID + 3);
  auto robot = sys.start_robot();
  auto hmi1 = sys.start_hmi(SystemFixture::scripted_speed(0.3), "hmi1");
  const auto first = sys.observer().wait_robot(
      [](const RobotStateRecord& r) { return r.state == kTeleop && r.controller_session_id != 0; },
      20.0);
  ASSERT_GE(first.t_s, 0.0);
  auto hmi2 = sys.start_hmi(SystemFixture::scripted_speed(0.0), "hmi2");
  const auto rejected = sys.observer().wait_robot(
      [&](const RobotStateRecord& r) {
        return r.t_s > first.t_s && r.rejected_foreign_commands > 100;
      },
      10.0);
  ASSERT_GE(rejected.t_s, 0.0) << "the second HMI's commands were not rejected and counted";
  EXPECT_EQ(rejected.controller_session_id, first.controller_session_id)
      << "control moved to the second HMI";
  EXPECT_EQ(rejected.state, kTeleop);
  hmi1->signal(SIGTERM);  // the first session ends on purpose
  ASSERT_EQ(hmi1->wait(10), 0);
  const auto handed = sys.observer().wait_robot(
      [&](const RobotStateRecord& r) {
        return r.controller_session_id != 0 &&
               r.controller_session_id != first.controller_session_id && r.state == kTeleop;
      },
      10.0);
  EXPECT_GE(handed.t_s, 0.0) << "the second HMI never got control after the first ended";
  hmi2->signal(SIGTERM);
  hmi2->wait(10);
  robot->signal(SIGTERM);
  robot->wait(10);
}

struct DeviceFaultCase {
  const char* name;
  std::vector<std::string> robot_args;
  std::uint32_t expected_state;
  std::uint32_t expected_flag;  // RobotState.device_fault_flags bit of this fault
  const char* expected_name;    // its decoded name (msg_names, as the HMI prints it)
  std::uint32_t must_not_flag;  // what it used to be confused with
};

// The no-reply bit of every motor (bits 8 + 4 i).
constexpr std::uint32_t kAnyMotorNoReply = 0x1111u << msg::DEVICE_FAULT_MOTOR_SHIFT;

TEST(SafetySystem, when_a_motor_goes_silent_or_the_imu_stalls_expect_faulted_damped_and_no_crash) {
  const std::vector<DeviceFaultCase> cases = {
      // A silent left wheel once read as "IMU stale" (the layout overlapped): not any more.
      {"silent wheel motor",
       {"--set", "devices.inject.silent_motor=wheel_left", "--set",
        "devices.inject.silent_after_s=4"},
       msg::SAFETY_STATE_FAULTED,
       msg::DEVICE_FAULT_MOTOR_NO_REPLY
           << (msg::DEVICE_FAULT_MOTOR_SHIFT + 2 * msg::DEVICE_FAULT_MOTOR_CODE_BITS),
       "wheel_left no reply",
       msg::DEVICE_FAULT_IMU_STALE | msg::DEVICE_FAULT_FALLEN},
      {"stale IMU",
       {"--set", "devices.inject.imu_stop_after_s=4"},
       msg::SAFETY_STATE_FAULTED,
       msg::DEVICE_FAULT_IMU_STALE,
       "IMU stale",
       kAnyMotorNoReply},
  };
  int k = 0;
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    SystemFixture sys(SATYRR_TEST_DOMAIN_ID + 4 + k++);
    auto robot = sys.start_robot(c.robot_args);
    auto hmi = sys.start_hmi(SystemFixture::scripted_speed(0.3));
    const auto fault = sys.wait_state(c.expected_state, 20.0);
    ASSERT_GE(fault.t_s, 0.0) << "no fault state";
    const auto damped = sys.observer().wait_robot(
        [&](const RobotStateRecord& r) { return r.t_s >= fault.t_s && r.motors_damped; }, 2.0);
    EXPECT_GE(damped.t_s, 0.0) << "motors not damped in the fault state";
    // RobotState names the fault as itself only (RobotState.msg's layout, no overlaps).
    const auto flagged = sys.observer().wait_robot(
        [&](const RobotStateRecord& r) {
          return r.t_s >= fault.t_s && (r.device_fault_flags & c.expected_flag) != 0;
        },
        2.0);
    EXPECT_GE(flagged.t_s, 0.0) << "fault bit 0x" << std::hex << c.expected_flag << " never set";
    if (flagged.t_s >= 0.0) {
      const std::string names = msg_names::device_fault_names(flagged.device_fault_flags);
      EXPECT_NE(names.find(c.expected_name), std::string::npos) << names;
      EXPECT_EQ(flagged.device_fault_flags & c.must_not_flag, 0u) << names;
    }
    std::this_thread::sleep_for(milliseconds(1000));
    EXPECT_FALSE(robot->wait(0).has_value()) << "robot_agent died";
    EXPECT_FALSE(hmi->wait(0).has_value()) << "hmi_agent died";
    hmi->signal(SIGTERM);
    EXPECT_EQ(hmi->wait(10), 0);
    robot->signal(SIGTERM);
    const auto rc = robot->wait(10);
    ASSERT_TRUE(rc.has_value());
    EXPECT_EQ(*rc, 3) << "a robot that ends faulted exits with status 3";
  }
}

TEST(SafetySystem, when_commands_carry_nan_inf_or_absurd_values_expect_safe_stop_and_no_crash) {
  SystemFixture sys(SATYRR_TEST_DOMAIN_ID + 6);
  auto robot = sys.start_robot();
  ASSERT_GE(sys.wait_state(msg::SAFETY_STATE_BALANCING, 20.0).t_s, 0.0);
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<std::pair<const char*, double>> bad = {
      {"NaN", std::numeric_limits<double>::quiet_NaN()},
      {"+Inf", inf},
      {"-Inf", -inf},
      {"absurd", 1e9}};
  std::uint64_t session = 0xABC0;
  for (const auto& [name, value] : bad) {
    SCOPED_TRACE(name);
    msg::TeleopCommand cmd;
    cmd.header().session_id(++session);
    cmd.mode(msg::COMMAND_MODE_VELOCITY);
    std::uint32_t seq = 0;
    auto send = [&](double v, bool arm, int n) {
      sys.observer().publish_commands(cmd, seq, v, arm, n);
    };
    // Until the robot echoes this session (discovery, then adoption), then a rising arm edge.
    const double t0 = sys.observer().now_s();
    while (sys.observer().now_s() - t0 < 8.0) {
      send(0.0, false, 20);
      const auto& states = sys.observer().robot_states();
      if (!states.empty() && states.back().echo_session_id == session) break;
    }
    send(0.0, false, 1100);  // the previous session's 1 s control timeout passes
    const double arm_t = sys.observer().now_s();
    send(0.0, true, 200);
    send(0.0, false, 100);
    ASSERT_GE(
        sys.observer()
            .wait_robot(
                [&](const RobotStateRecord& r) { return r.t_s > arm_t && r.state == kTeleop; }, 1.0)
            .t_s,
        0.0)
        << "the test's own HMI could not arm; robot state "
        << sys.observer().robot_states().back().state << " reason "
        << sys.observer().robot_states().back().reason << " echo "
        << sys.observer().robot_states().back().echo_session_id;
    const double bad_t = sys.observer().now_s();
    send(value, false, 100);
    const auto stop = sys.observer().wait_robot(
        [&](const RobotStateRecord& r) { return r.t_s > bad_t && r.state == kSafeStop; }, 1.0);
    EXPECT_GE(stop.t_s, 0.0) << "no safe-stop on a " << name << " command";
    EXPECT_TRUE(stop.reason == 6 || stop.reason == 7)
        << "reason " << stop.reason << " (6 non-finite, 7 out of range)";
    EXPECT_FALSE(robot->wait(0).has_value()) << "robot_agent died";
  }
  EXPECT_LT(sys.max_abs_pitch_since(0.0), 10 * kDeg);
  robot->signal(SIGTERM);
  EXPECT_EQ(robot->wait(10), 0);
}

}  // namespace
}  // namespace satyrr::testing
