// SIGTERM (systemctl stop) of a driving robot_agent: a controlled stop, then lowered, then
// damped (settle then cut, unlatched), then exit 0 within systemd's TimeoutStopSec, and no
// fall before the motors were damped.
#include <chrono>
#include <satyrr_msgs/wire.hpp>
#include <thread>

#include "satyrr/testing/process.hpp"
#include "system_fixture.hpp"

namespace satyrr::testing {
namespace {

namespace msg = satyrr::wire;
constexpr auto kTeleop = static_cast<std::uint32_t>(msg::SAFETY_STATE_TELEOPERATED);
constexpr auto kEstopped = static_cast<std::uint32_t>(msg::SAFETY_STATE_ESTOPPED);
constexpr double kTimeoutStopSec = 10.0;  // deploy/systemd/satyrr-robot-agent.service.in
constexpr double kFallPitchRad = 0.6;     // control.fall.pitch_limit_rad (robot_model.yaml)

TEST(Shutdown,
     when_sigterm_while_driving_at_1_mps_expect_controlled_stop_lowered_damped_then_exit_0) {
  SystemFixture sys(SATYRR_TEST_DOMAIN_ID);
  auto robot = sys.start_robot();
  auto hmi = sys.start_hmi(SystemFixture::scripted_speed(1.0));
  const auto driving = sys.observer().wait_robot(
      [](const RobotStateRecord& r) { return r.state == kTeleop && r.velocity_mps > 0.95; }, 20.0);
  ASSERT_GE(driving.t_s, 0.0) << "the robot never drove at 1 m/s";

  const auto t0 = std::chrono::steady_clock::now();
  const double term_t = sys.observer().now_s();
  robot->signal(SIGTERM);  // the operator keeps commanding 1 m/s
  const auto rc = robot->wait(kTimeoutStopSec);
  const double took_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(rc.has_value()) << "robot_agent did not exit within TimeoutStopSec";
  EXPECT_EQ(*rc, 0) << robot->stderr_text();
  std::printf("SIGTERM at 1 m/s: exit %d after %.2f s\n", *rc, took_s);

  // The states it published on the way: ESTOPPED balancing (stop, lower), then damped; never
  // the fall detector's pitch while balancing.
  double estop_t = -1.0, damped_t = -1.0, max_pitch_balancing = 0.0, v_at_damp = 0.0;
  for (const auto& r : sys.observer().robot_states()) {
    if (r.t_s < term_t) continue;
    if (estop_t < 0 && r.state == kEstopped) estop_t = r.t_s;
    if (estop_t >= 0 && damped_t < 0 && r.motors_damped) {
      damped_t = r.t_s;
      v_at_damp = r.velocity_mps;
    }
    if (damped_t < 0) max_pitch_balancing = std::max(max_pitch_balancing, std::abs(r.pitch_rad));
  }
  std::printf(
      "  ESTOPPED after %.2f s, damped after %.2f s at %.3f m/s, max |pitch| before %.1f deg\n",
      estop_t - term_t, damped_t - term_t, v_at_damp, max_pitch_balancing / kDeg);
  ASSERT_GE(estop_t, 0.0) << "no controlled stop was published";
  ASSERT_GE(damped_t, estop_t) << "the motors were not damped before the exit";
  EXPECT_GT(damped_t - estop_t, 0.5) << "damped before a stop and a lowering could have happened";
  EXPECT_LT(std::abs(v_at_damp), 0.1) << "damped while still moving";
  EXPECT_LT(max_pitch_balancing, kFallPitchRad) << "fell before damping";

  const std::string summary = read_file(sys.dir() + "/robot_summary.yaml");
  EXPECT_NE(summary.find("settled: true"), std::string::npos) << summary;
  EXPECT_NE(summary.find("fell_before_damped: false"), std::string::npos) << summary;
  EXPECT_NE(summary.find("state: TELEOPERATED"), std::string::npos)
      << "the run's outcome is reported as it was";
  hmi->signal(SIGTERM);
  hmi->wait(10);
}

}  // namespace
}  // namespace satyrr::testing
