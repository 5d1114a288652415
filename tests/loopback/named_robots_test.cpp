// Named robots on one DDS domain (issue 25 item 1): two robot agents (`alpha`, `beta`) and one
// HMI per robot, loopback, all on one domain. Every topic of a robot lives under its name
// (rt/<robot>/..., idl/topics.tsv), so each robot is driven by its own HMI only: alpha at
// 0.5 m/s, beta at 0.25 m/s, each under its own HMI's session. A third HMI naming `alpha`
// while alpha is controlled is refused and counted by alpha (foreign session); an HMI naming
// `gamma` (no such robot) arms nothing and says so (NO-ROBOT, summary robot_seen: false).
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>

#include "system_fixture.hpp"

namespace satyrr::testing {
namespace {

namespace msg = satyrr::wire;
using std::chrono::milliseconds;

constexpr double kAlphaSpeedMps = 0.5;
constexpr double kBetaSpeedMps = 0.25;

std::vector<std::string> named(const std::string& robot, std::vector<std::string> args = {}) {
  args.insert(args.end(), {"--set", "dds.robot_name=" + robot});
  return args;
}

// The HMI session id an HmiState observer saw (0: none yet).
std::uint64_t hmi_session(const DdsObserver& o) {
  const auto hs = o.hmi_states();
  return hs.empty() ? 0 : hs.back().session_id;
}

// Mean velocity over the robot's TELEOPERATED states since t_s, and the distance travelled.
struct Drive {
  double mean_velocity_mps = 0.0;
  double distance_m = 0.0;
  std::size_t states = 0;
};
Drive drive_since(const DdsObserver& o, double t_s) {
  Drive d;
  double first_x = 0.0, sum_v = 0.0;
  bool first = true;
  for (const auto& r : o.robot_states()) {
    if (r.t_s < t_s || r.state != msg::SAFETY_STATE_TELEOPERATED) continue;
    if (first) first_x = r.position_m;
    first = false;
    sum_v += r.velocity_mps;
    d.distance_m = r.position_m - first_x;
    ++d.states;
  }
  if (d.states > 0) d.mean_velocity_mps = sum_v / static_cast<double>(d.states);
  return d;
}

TEST(NamedRobots,
     when_two_robots_and_two_hmis_share_a_domain_expect_each_robot_driven_by_its_own_hmi_only) {
  // Two observers in this process (the fixture's follows alpha): the fewer participants, the
  // less discovery and teardown under load.
  SystemFixture sys(SATYRR_TEST_DOMAIN_ID, "alpha");
  DdsObserver& alpha_obs = sys.observer();
  DdsObserver beta_obs(SATYRR_TEST_DOMAIN_ID, SATYRR_PROFILES_FILE, "beta", 7);
  // Each phase said as it starts (flushed), so a run stopped by the timeout shows where.
  const auto phase = [](const char* what) {
    std::printf("phase: %s\n", what);
    std::fflush(stdout);
  };
  phase("start the agents");
  std::filesystem::create_directories(sys.dir() + "/alpha.state");
  std::filesystem::create_directories(sys.dir() + "/beta.state");
  auto alpha = sys.start_robot_in(sys.dir() + "/alpha.state", named("alpha"), "alpha");
  auto beta = sys.start_robot_in(sys.dir() + "/beta.state", named("beta"), "beta");
  auto hmi_a =
      sys.start_hmi(named("alpha", SystemFixture::scripted_speed(kAlphaSpeedMps)), "hmi_a");
  auto hmi_b = sys.start_hmi(named("beta", SystemFixture::scripted_speed(kBetaSpeedMps)), "hmi_b");
  auto hmi_g = sys.start_hmi(named("gamma", SystemFixture::scripted_speed(0.5)), "hmi_g");

  const auto armed = [](const RobotStateRecord& r) {
    return r.state == msg::SAFETY_STATE_TELEOPERATED && r.controller_session_id != 0;
  };
  phase("wait for both robots armed");
  const RobotStateRecord a0 = alpha_obs.wait_robot(armed, 30.0);
  const RobotStateRecord b0 = beta_obs.wait_robot(armed, 30.0);
  ASSERT_GE(a0.t_s, 0.0) << "alpha was never armed";
  ASSERT_GE(b0.t_s, 0.0) << "beta was never armed";
  const std::uint64_t session_a = hmi_session(alpha_obs);
  const std::uint64_t session_b = hmi_session(beta_obs);
  ASSERT_NE(session_a, 0U);
  ASSERT_NE(session_b, 0U);
  EXPECT_NE(session_a, session_b);
  EXPECT_EQ(a0.controller_session_id, session_a) << "alpha is controlled by another HMI";
  EXPECT_EQ(b0.controller_session_id, session_b) << "beta is controlled by another HMI";

  phase("a second HMI naming alpha");
  // A third HMI naming alpha while alpha is controlled: refused (foreign session), counted.
  const std::uint32_t foreign_before = alpha_obs.robot_states().back().rejected_foreign_commands;
  auto hmi_a2 =
      sys.start_hmi(named("alpha", SystemFixture::scripted_speed(kBetaSpeedMps)), "hmi_a2");
  std::this_thread::sleep_for(milliseconds(4000));
  const double t_cruise = alpha_obs.now_s() - 2.0;
  const RobotStateRecord a1 = alpha_obs.robot_states().back();
  const RobotStateRecord b1 = beta_obs.robot_states().back();
  EXPECT_EQ(a1.controller_session_id, session_a) << "the third HMI took alpha";
  EXPECT_EQ(b1.controller_session_id, session_b);
  EXPECT_GT(a1.rejected_foreign_commands, foreign_before + 500U)
      << "alpha did not refuse and count the second HMI naming it";
  EXPECT_EQ(b1.rejected_foreign_commands, 0U) << "beta saw another robot's HMI";

  // Each robot at its own HMI's speed (the last 2 s, cruising).
  const Drive da = drive_since(alpha_obs, t_cruise);
  const Drive db = drive_since(beta_obs, t_cruise);
  std::printf("alpha: %.3f m/s over %zu states, beta: %.3f m/s over %zu states\n",
              da.mean_velocity_mps, da.states, db.mean_velocity_mps, db.states);
  EXPECT_NEAR(da.mean_velocity_mps, kAlphaSpeedMps, 0.08);
  EXPECT_NEAR(db.mean_velocity_mps, kBetaSpeedMps, 0.08);

  phase("stop the agents");
  // gamma: no robot of that name; its HMI armed nothing and says so.
  for (auto* h : {&hmi_g, &hmi_a2, &hmi_a, &hmi_b}) (*h)->signal(SIGTERM);
  for (auto* h : {&hmi_g, &hmi_a2, &hmi_a, &hmi_b}) EXPECT_EQ((*h)->wait(15), 0);
  for (auto* r : {&alpha, &beta}) (*r)->signal(SIGTERM);
  for (auto* r : {&alpha, &beta}) EXPECT_EQ((*r)->wait(15), 0);
  phase("read the summaries");
  const YAML::Node g = YAML::LoadFile(sys.dir() + "/hmi_g_summary.yaml")["hmi_agent"];
  EXPECT_EQ(g["robot_name"].as<std::string>(), "gamma");
  EXPECT_FALSE(g["robot_seen"].as<bool>()) << "an HMI naming an absent robot saw a robot";
  const YAML::Node a = YAML::LoadFile(sys.dir() + "/alpha_summary.yaml")["robot_agent"];
  EXPECT_EQ(a["robot_name"].as<std::string>(), "alpha");
  EXPECT_EQ(YAML::LoadFile(sys.dir() + "/hmi_a_summary.yaml")["hmi_agent"]["robot_name"]
                .as<std::string>(),
            "alpha");
  phase("done (teardown follows)");
}

}  // namespace
}  // namespace satyrr::testing
