// Control authority without DDS Security (issue 14): a second participant on the agents'
// domain, built from the project's own IDL (DdsObserver), makes each naive forgery against a
// live robot driven by a live HMI. The HMI stands still (scripted 0 m/s, armed), so any motion
// is the attacker's. For each attack: the robot does not move (distance and velocity from
// RobotState), the rejection is counted (RobotState), the HMI keeps control, and after the
// attack no stale / safe-stop cycling.
#include <satyrr_msgs/LinkStats.h>
#include <satyrr_msgs/OperatorControl.h>
#include <satyrr_msgs/TeleopCommand.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include "held_window.hpp"
#include "system_fixture.hpp"

namespace satyrr::testing {
namespace {

namespace msg = satyrr::wire;
using std::chrono::milliseconds;

constexpr std::uint32_t kTeleop = msg::SAFETY_STATE_TELEOPERATED;
constexpr std::uint32_t kEstopped = msg::SAFETY_STATE_ESTOPPED;

// The live pair: robot + scripted HMI at 0 m/s, armed, and the HMI's session id.
struct LivePair {
  explicit LivePair(int domain, const std::vector<std::string>& robot_extra = {},
                    const std::vector<std::string>& hmi_extra = {})
      : sys(domain) {
    robot = sys.start_robot(robot_extra);
    auto args = SystemFixture::scripted_speed(0.0);
    args.insert(args.end(), {"--set", "operator.fifo=" + sys.fifo("hmi")});
    args.insert(args.end(), hmi_extra.begin(), hmi_extra.end());
    hmi = sys.start_hmi(args);
    const auto armed = sys.observer().wait_robot(
        [](const RobotStateRecord& r) {
          return r.state == kTeleop && r.controller_session_id != 0;
        },
        25.0);
    if (armed.t_s < 0.0) return;
    hmi_session = armed.controller_session_id;
    std::this_thread::sleep_for(milliseconds(1000));  // settled in place
  }
  ~LivePair() {
    if (hmi) {
      hmi->signal(SIGTERM);
      hmi->wait(10);
    }
    if (robot) {
      robot->signal(SIGTERM);
      robot->wait(15);
    }
  }
  RobotStateRecord last() { return sys.observer().robot_states().back(); }
  // How long the RobotStates since t_s span (s).
  double rs_span_s(double t_s) {
    const auto rs = since(t_s);
    return rs.size() < 2 ? 0.0 : rs.back().t_s - rs.front().t_s;
  }
  // The robot's RobotState records since t_s.
  std::vector<RobotStateRecord> since(double t_s) {
    std::vector<RobotStateRecord> out;
    for (const auto& r : sys.observer().robot_states()) {
      if (r.t_s >= t_s) out.push_back(r);
    }
    return out;
  }
  // Everything since t_s held by the HMI (held_window.hpp: TELEOPERATED under its session,
  // not moved, no loop overruns added; one measured host stall and its stale SAFE_STOP excused).
  // `attack`: the window is an attack's (its loop overruns are judged; after an attack only the
  // state and the motion are).
  HeldWindow expect_held_by_the_hmi_since(double t_s, const char* what, bool attack = true) {
    HeldWindow v = judge_held_window(since(t_s), hmi_session, attack, what);
    std::printf("%s\n", v.summary.c_str());
    if (v.only_overruns_over_budget) {
      // Held, but over the overrun budget: a quiet window as long, right after, tells a loaded
      // host (over the budget too) from overruns the attack added (held_window.hpp).
      const double quiet_from = sys.observer().now_s();
      const double length_s = rs_span_s(t_s);
      std::this_thread::sleep_for(std::chrono::duration<double>(length_s));
      const HeldWindow quiet =
          judge_held_window(since(quiet_from), hmi_session, true, std::string(what) + " (quiet)");
      std::printf("%s\n", quiet.summary.c_str());
      if (loaded_host_explains(v, quiet)) {
        std::printf(
            "%s: the quiet window after it is over the budget too: a loaded host, "
            "excused\n",
            what);
        v.failures.clear();
      }
    }
    for (const auto& f : v.failures) ADD_FAILURE() << f;
    if (!v.failures.empty()) std::printf("%s transitions:\n%s", what, v.transitions.c_str());
    return v;
  }

  SystemFixture sys;
  std::unique_ptr<ChildProcess> robot;
  std::unique_ptr<ChildProcess> hmi;
  std::uint64_t hmi_session = 0;
};

msg::TeleopCommand drive_command(std::uint64_t session, double v_mps) {
  msg::TeleopCommand c;
  c.header().session_id(session);
  c.mode(msg::COMMAND_MODE_VELOCITY);
  c.forward_velocity_mps(v_mps);
  return c;
}

// The HMI's newest seq as the robot echoes it.
std::uint32_t hmi_seq(LivePair& p) { return p.last().echo_seq; }

TEST(
    ForgedControl,
    when_another_participant_forges_commands_expect_the_robot_not_to_move_and_the_hmi_to_keep_control) {
  LivePair p(SATYRR_TEST_DOMAIN_ID, {"--set", "link.clocks_synchronised=false"},
             {"--set", "link.clocks_synchronised=false"});
  ASSERT_NE(p.hmi_session, 0U) << "the HMI never armed";
  auto& attacker = p.sys.observer();

  // 1. Same-session sequence-jump hijack from the attacker's own writer (the attack:
  //    it used to make the real HMI's commands "replayed" and drive at 1 m/s).
  {
    SCOPED_TRACE("seq-jump hijack");
    const double t0 = attacker.now_s();
    msg::TeleopCommand c = drive_command(p.hmi_session, 1.0);
    std::uint32_t seq = hmi_seq(p) + 100'000;
    attacker.publish_commands(c, seq, 1.0, false, 300);
    attacker.publish_commands(c, seq, 1.0, true, 300);  // and an arm edge, for good measure
    attacker.publish_commands(c, seq, 1.0, false, 1400);
    p.expect_held_by_the_hmi_since(t0, "seq-jump hijack");
    EXPECT_GE(p.last().rejected_foreign_writer, 1500U) << "the forged commands were not counted";
  }
  // 2. A new session while the HMI is live: arm edge, then 1 m/s.
  {
    SCOPED_TRACE("new session");
    const double t0 = attacker.now_s();
    const std::uint32_t foreign_before = p.last().rejected_foreign_commands;
    msg::TeleopCommand c = drive_command(0xBAD5E55, 0.0);
    std::uint32_t seq = 0;
    attacker.publish_commands(c, seq, 0.0, false, 200);
    attacker.publish_commands(c, seq, 0.0, true, 200);
    attacker.publish_commands(c, seq, 1.0, false, 1600);
    p.expect_held_by_the_hmi_since(t0, "new session");
    EXPECT_GE(p.last().rejected_foreign_commands, foreign_before + 1500U);
  }
  // 3. Replay of captured commands: the HMI's own, re-sent from the attacker's writer (at
  //    their seqs, and shifted ahead of the live stream) with a drive at 1 m/s in them.
  {
    SCOPED_TRACE("replay");
    std::vector<CommandRecord> captured;
    for (const auto& r : attacker.commands()) {
      if (r.session_id == p.hmi_session) captured.push_back(r);
    }
    ASSERT_GT(captured.size(), 1000U) << "nothing captured of the HMI's stream";
    captured.erase(captured.begin(), captured.end() - 1000);
    const double t0 = attacker.now_s();
    const std::uint32_t writer_before = p.last().rejected_foreign_writer;
    for (std::uint32_t shift : {0U, 2000U}) {
      const std::uint32_t base = shift == 0 ? 0 : hmi_seq(p) + shift - captured.front().seq;
      for (const auto& r : captured) {
        msg::TeleopCommand c = drive_command(r.session_id, 1.0);
        c.header().seq(r.seq + base);
        c.arm_request(r.arm_request);
        attacker.publish_command(c);
        std::this_thread::sleep_for(milliseconds(1));
      }
    }
    std::this_thread::sleep_for(milliseconds(500));
    p.expect_held_by_the_hmi_since(t0, "replay");
    EXPECT_GE(p.last().rejected_foreign_writer, writer_before + 1900U);
  }
  // 4. A forged LinkStats clock offset (the robot judges one-way latency with the HMI's
  //    offset when the clocks are not declared synchronised): +500 ms would degrade it.
  {
    SCOPED_TRACE("forged LinkStats offset");
    const double t0 = attacker.now_s();
    msg::LinkStats ls;
    ls.header().session_id(p.hmi_session);
    ls.side(msg::LINK_SIDE_HMI);
    ls.clock_offset_valid(true);
    ls.clock_offset_ms(-500.0);  // robot - hmi: the robot would add 500 ms to every one-way latency
    for (int i = 0; i < 80; ++i) {  // 4 s at 20 Hz, beyond the latency hold (1.5 s)
      ls.header().seq(static_cast<std::uint32_t>(i + 1));
      attacker.publish_link_stats(ls);
      std::this_thread::sleep_for(milliseconds(50));
    }
    p.expect_held_by_the_hmi_since(t0, "forged LinkStats");
    EXPECT_GE(p.last().rejected_link_stats, 60U);
  }
  // After all of it: no stale / safe-stop cycling.
  const double after = attacker.now_s();
  std::this_thread::sleep_for(milliseconds(2000));
  p.expect_held_by_the_hmi_since(after, "after the attacks", false);
  EXPECT_EQ(p.last().rejected_implausible_seq, 0U)
      << "the attacker's seqs never reached the plausibility check";
}

TEST(ForgedControl,
     when_another_participant_floods_10_khz_expect_no_safe_stop_no_overrun_and_the_hmi_in_control) {
  LivePair p(SATYRR_TEST_DOMAIN_ID + 1);
  ASSERT_NE(p.hmi_session, 0U) << "the HMI never armed";
  auto& attacker = p.sys.observer();
  const double t0 = attacker.now_s();
  const std::uint32_t writer_before = p.last().rejected_foreign_writer;
  // 10 000 samples a second for 5 s (paced by the clock), the HMI's session id, 1 m/s, seqs
  // running ahead; the attacker does not record its own flood.
  attacker.record_commands(false);
  msg::TeleopCommand c = drive_command(p.hmi_session, 1.0);
  std::uint32_t seq = hmi_seq(p) + 10;
  int sent = 0;
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    const double elapsed_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed_s >= 5.0) break;
    for (const int due = static_cast<int>(elapsed_s * 10'000.0); sent < due; ++sent) {
      c.header().seq(++seq);
      attacker.publish_command(c);
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  attacker.record_commands(true);
  const double rate_hz =
      sent / std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("flood: %d samples at %.0f Hz\n", sent, rate_hz);
  // Paced for 10 kHz; on this shared two-core machine the attacker reaches 5.5-6 kHz of it
  // (load ~8): at least five times the real stream's rate, or the test proves nothing.
  EXPECT_GT(rate_hz, 5000.0) << "the flood was not a flood (the attacker could not keep up)";
  std::this_thread::sleep_for(milliseconds(300));
  const HeldWindow flood = p.expect_held_by_the_hmi_since(t0, "flood");
  // No safe stop but the one a measured host stall forces (held_window.hpp).
  if (!flood.stall_departure_excused) {
    for (const auto& r : p.since(t0)) {
      EXPECT_NE(r.state, msg::SAFETY_STATE_SAFE_STOP) << "safe-stop at t " << r.t_s;
    }
  }
  EXPECT_GE(p.last().rejected_foreign_writer, writer_before + static_cast<std::uint32_t>(sent / 2))
      << "the flood's samples were not counted";
  const double after = attacker.now_s();
  std::this_thread::sleep_for(milliseconds(2000));
  p.expect_held_by_the_hmi_since(after, "after the flood", false);
}

TEST(
    ForgedControl,
    when_another_participant_forges_an_estop_reset_or_a_session_end_expect_latched_and_control_kept) {
  LivePair p(SATYRR_TEST_DOMAIN_ID + 2);
  ASSERT_NE(p.hmi_session, 0U) << "the HMI never armed";
  auto& attacker = p.sys.observer();
  // A forged session_ended of the live controlling session: ignored.
  {
    const double t0 = attacker.now_s();
    msg::OperatorControl oc;
    oc.header().session_id(p.hmi_session);
    oc.session_ended(true);
    for (std::uint32_t i = 1; i <= 10; ++i) {
      oc.header().seq(i);
      attacker.publish_operator_control(oc);
      std::this_thread::sleep_for(milliseconds(100));
    }
    p.expect_held_by_the_hmi_since(t0, "forged session_ended");
    EXPECT_GE(p.last().rejected_operator_control, 1U) << "the forged end was not counted";
  }
  // The HMI latches an e-stop; the attacker resets it (explicitly: a changed count) under the
  // latching session's id and under its own.
  SystemFixture::say(p.sys.fifo("hmi"), "estop");
  const auto stopped = p.sys.wait_state(kEstopped, 3.0);
  ASSERT_GE(stopped.t_s, 0.0) << "the HMI's e-stop did not stop the robot";
  const std::uint32_t refused_before = p.last().rejected_operator_control;
  const double t_forge = attacker.now_s();
  for (std::uint64_t session : {p.hmi_session, std::uint64_t{0xBAD5E55}}) {
    msg::OperatorControl oc;
    oc.header().session_id(session);
    oc.estop(false);
    for (std::uint32_t i = 1; i <= 6; ++i) {
      oc.header().seq(i);
      oc.estop_reset_count(100 + i);
      attacker.publish_operator_control(oc);
      std::this_thread::sleep_for(milliseconds(150));
    }
  }
  std::this_thread::sleep_for(milliseconds(500));
  for (const auto& r : p.since(t_forge)) {
    EXPECT_EQ(r.state, kEstopped) << "the latch was cleared at t " << r.t_s;
  }
  EXPECT_GE(p.last().rejected_operator_control, refused_before + 2U)
      << "the forged resets were not counted";
  EXPECT_EQ(p.last().controller_session_id, p.hmi_session);
  // The latching session's own explicit reset still works.
  SystemFixture::say(p.sys.fifo("hmi"), "reset");
  const auto released = attacker.wait_robot(
      [&](const RobotStateRecord& r) { return r.t_s > t_forge && r.state != kEstopped; }, 5.0);
  EXPECT_GE(released.t_s, 0.0) << "the HMI's own reset did not release its e-stop";
}

TEST(
    ForgedControl,
    when_hmi_restarts_while_latched_expect_still_latched_and_reset_only_by_the_explicit_local_action) {
  SystemFixture sys(SATYRR_TEST_DOMAIN_ID + 3);
  const std::string estop_file = sys.dir() + "/estop";
  auto robot = sys.start_robot({"--set", "devices.local_estop_file=" + estop_file});
  auto args = SystemFixture::scripted_speed(0.0);
  args.insert(args.end(), {"--set", "operator.fifo=" + sys.fifo("hmi1")});
  auto hmi1 = sys.start_hmi(args, "hmi1");
  ASSERT_GE(sys.wait_state(kTeleop, 25.0).t_s, 0.0) << "the HMI never armed";
  // An e-stop and its reset first (the HMI's reset count is 1 now), then an e-stop again.
  SystemFixture::say(sys.fifo("hmi1"), "estop");
  ASSERT_GE(sys.wait_state(kEstopped, 3.0).t_s, 0.0);
  std::this_thread::sleep_for(milliseconds(500));
  SystemFixture::say(sys.fifo("hmi1"), "reset");
  const double t_reset = sys.observer().now_s();
  ASSERT_GE(
      sys.observer()
          .wait_robot(
              [&](const RobotStateRecord& r) { return r.t_s > t_reset && r.state != kEstopped; },
              5.0)
          .t_s,
      0.0)
      << "the HMI's own reset did not release its e-stop";
  SystemFixture::say(sys.fifo("hmi1"), "estop");
  ASSERT_GE(sys.wait_state(kEstopped, 3.0).t_s, 0.0);
  hmi1->signal(SIGKILL);
  ASSERT_TRUE(hmi1->wait(5).has_value());
  // The restarted HMI (a new session, reset count 0: under the old mapping a change from 1,
  // i.e. a reset): the latch holds, and its operator's reset does not clear it either (the
  // latching session is gone; without DDS Security only the robot's local reset does).
  auto args2 = SystemFixture::scripted_speed(0.0);
  args2.insert(args2.end(), {"--set", "operator.fifo=" + sys.fifo("hmi2")});
  auto hmi2 = sys.start_hmi(args2, "hmi2");
  const double t_restart = sys.observer().now_s();
  ASSERT_GE(
      sys.observer()
          .wait_hmi([&](const HmiStateRecord& h) { return h.t_s > t_restart && h.link_up; }, 20.0)
          .t_s,
      0.0)
      << "the restarted HMI never saw the robot";
  std::this_thread::sleep_for(milliseconds(1500));
  SystemFixture::say(sys.fifo("hmi2"), "reset");
  std::this_thread::sleep_for(milliseconds(1500));
  for (const auto& r : sys.observer().robot_states()) {
    if (r.t_s > t_restart) {
      EXPECT_EQ(r.state, kEstopped)
          << "the latch was cleared at t " << r.t_s << " (restart at " << t_restart << ")";
    }
  }
  EXPECT_GE(sys.observer().robot_states().back().rejected_operator_control, 1U)
      << "the refused reset was not counted";
  // The explicit action at the robot: the local reset.
  { std::ofstream(estop_file + ".reset") << "\n"; }
  const double t_local = sys.observer().now_s();
  const auto cleared = sys.observer().wait_robot(
      [&](const RobotStateRecord& r) { return r.t_s > t_local && r.state != kEstopped; }, 5.0);
  EXPECT_GE(cleared.t_s, 0.0) << "the local reset did not clear the orphaned HMI latch";
  hmi2->signal(SIGTERM);
  hmi2->wait(10);
  robot->signal(SIGTERM);
  const auto rc = robot->wait(15);
  ASSERT_TRUE(rc.has_value());
  EXPECT_TRUE(*rc == 0 || *rc == 3)
      << "robot_agent exit " << *rc;  // a damped WIP may fall (SAFETY.md)
}

}  // namespace
}  // namespace satyrr::testing
