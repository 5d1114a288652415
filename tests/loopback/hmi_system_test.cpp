// Whole-system HMI scenarios: the simulated pilot produces raw load-cell forces and actuator
// lengths; hmi_agent computes CoP, torso kinematics, spring and mapping at 1 kHz and drives
// the simulated robot through robot_agent, over real Fast DDS.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <thread>

#include "satyrr/hmi_io/hmi_setup.hpp"
#include "system_fixture.hpp"

namespace satyrr::testing {
namespace {

namespace msg = satyrr::wire;
using std::chrono::milliseconds;

struct MarkCase {
  const char* pilot;  // profile file under deploy/config/pilots
  const char* mapping;
};

TEST(HmiSystem,
     when_the_simulated_pilot_drives_to_the_4m_mark_expect_arrival_within_0_3m_without_falling) {
  int k = 0;
  for (const MarkCase c :
       {MarkCase{"pilot_b.yaml", "velocity"}, MarkCase{"pilot_a.yaml", "acceleration"}}) {
    SCOPED_TRACE(c.mapping);
    SystemFixture sys(SATYRR_TEST_DOMAIN_ID + k++);
    auto robot = sys.start_robot();
    auto hmi = sys.start_hmi({"--set", std::string("pilot_file=pilots/") + c.pilot, "--set",
                              "goal.enabled=true", "--set", "goal.distance_m=4.0"});
    // Arrived: within 0.3 m of the mark and standing (|v| < 0.05 m/s) for 1.5 s.
    double still_since = -1.0;
    const auto arrived = sys.observer().wait_robot(
        [&](const RobotStateRecord& r) {
          const bool near = std::abs(r.position_m - 4.0) < 0.3 && std::abs(r.velocity_mps) < 0.05;
          if (!near) {
            still_since = -1.0;
            return false;
          }
          if (still_since < 0.0) still_since = r.t_s;
          return r.t_s - still_since > 1.5;
        },
        45.0);
    hmi->signal(SIGTERM);
    ASSERT_EQ(hmi->wait(10), 0);
    robot->signal(SIGTERM);
    ASSERT_EQ(robot->wait(10), 0) << robot->stderr_text();
    const YAML::Node b =
        YAML::LoadFile(sys.dir() + "/robot_summary.yaml")["robot_agent"]["balance"];
    ASSERT_GE(arrived.t_s, 0.0) << "never stopped within 0.3 m of the mark; ended at "
                                << b["distance_m"].as<double>();
    EXPECT_NEAR(b["distance_m"].as<double>(), 4.0, 0.3);
    EXPECT_FALSE(b["fell"].as<bool>());
    EXPECT_LT(b["max_abs_true_pitch_deg"].as<double>(), 15.0);
    EXPECT_LT(sys.max_abs_pitch_since(0.0), 15 * kDeg);
  }
}

TEST(HmiSystem,
     when_the_pilot_leans_expect_1khz_commands_equal_to_the_mapping_of_the_measured_lean) {
  SystemFixture sys(SATYRR_TEST_DOMAIN_ID + 2);
  const std::string script = sys.dir() + "/lean.yaml";
  write_file(script, "keyframes:\n  - {t_s: 0.0, p_x_m: 0.0}\n  - {t_s: 1.5, p_x_m: 0.10}\n");
  auto robot = sys.start_robot();
  auto hmi =
      sys.start_hmi({"--set", "pilot_file=pilots/pilot_b.yaml", "--set", "pilot_script=" + script,
                     "--set", "goal.enabled=false", "--set", "operator.auto_arm=false"});
  ASSERT_GE(sys.observer().wait_hmi([](const HmiStateRecord& h) { return h.link_up; }, 20.0).t_s,
            0.0);
  std::this_thread::sleep_for(milliseconds(5000));
  hmi->signal(SIGTERM);
  ASSERT_EQ(hmi->wait(10), 0);

  const auto setup = hmi_io::load_hmi_setup(SATYRR_CONFIG_DIR "/hmi_devices.yaml",
                                            SATYRR_CONFIG_DIR "/pilots/pilot_b.yaml");
  const auto& mapping = setup.core.pilot.velocity;
  const auto commands = sys.observer().commands();
  const auto states = sys.observer().hmi_states();
  ASSERT_FALSE(commands.empty());
  ASSERT_FALSE(states.empty());
  // Rate: the last 3 s of the run at 1 kHz.
  const double end = commands.back().t_s;
  std::size_t n = 0;
  for (const auto& c : commands) n += c.t_s > end - 3.0 ? 1 : 0;
  EXPECT_GE(n, 2850U)
      << "commands in the last 3 s (1 kHz, less the loop's skipped periods on a busy machine)";
  // Values: each command equals the mapping of the lean the HMI measured (HmiState at 100 Hz,
  // sampled in the same step as a command).
  std::size_t compared = 0;
  for (const auto& h : states) {
    if (h.t_s < end - 3.0) continue;
    const CommandRecord* nearest = nullptr;
    for (const auto& c : commands) {
      if (nearest == nullptr || std::abs(c.t_s - h.t_s) < std::abs(nearest->t_s - h.t_s))
        nearest = &c;
    }
    ASSERT_NE(nearest, nullptr);
    EXPECT_NEAR(nearest->forward_velocity_mps, mapping(h.p_x_input_m), 0.02)
        << "p_x " << h.p_x_input_m;
    ++compared;
  }
  EXPECT_GT(compared, 200U);
  // The lean reached: 0.10 m of torso displacement, computed from raw cells and lengths.
  EXPECT_NEAR(states.back().p_x_input_m, 0.10, 0.02);
  EXPECT_NEAR(commands.back().forward_velocity_mps, mapping(0.10), 0.03);
  EXPECT_GT(commands.back().forward_velocity_mps, 0.3);
  robot->signal(SIGTERM);
  robot->wait(10);
}

// The robot's own ForceFeedback is rendered (force_feedback_system_test); another writer's
// samples (a third party, another session) are dropped at the HMI's edge and counted.
TEST(HmiSystem, when_a_third_party_publishes_force_feedback_expect_it_dropped_and_counted) {
  SystemFixture sys(SATYRR_TEST_DOMAIN_ID + 3);
  std::string devices = read_file(SATYRR_CONFIG_DIR "/hmi_devices.yaml");
  const auto at = devices.find("renderer: none");
  ASSERT_NE(at, std::string::npos);
  devices.replace(at, std::string("renderer: none").size(), "renderer: direct");
  write_file(sys.dir() + "/hmi_devices_ff.yaml", devices);
  auto robot = sys.start_robot();
  auto hmi = sys.start_hmi({"--set", "devices_file=" + sys.dir() + "/hmi_devices_ff.yaml", "--set",
                            "goal.enabled=false"});
  ASSERT_GE(sys.wait_state(msg::SAFETY_STATE_TELEOPERATED, 20.0).t_s, 0.0);
  std::this_thread::sleep_for(milliseconds(1500));  // spring and the robot's own feedback ramped in
  const auto before = sys.observer().hmi_states().back();
  const double start = sys.observer().now_s();
  while (sys.observer().now_s() - start < 1.5) {
    sys.observer().publish_force_feedback(true, 40.0, 0.0);
    std::this_thread::sleep_for(milliseconds(10));
  }
  double change = 0.0;
  for (const auto& h : sys.observer().hmi_states()) {
    if (h.t_s < start) continue;
    change = std::max(change, std::abs(h.actuator_force_n[0] - before.actuator_force_n[0]) +
                                  std::abs(h.actuator_force_n[1] - before.actuator_force_n[1]));
  }
  EXPECT_LT(change, 10.0) << "a third party's 40 N reached the actuators";
  hmi->signal(SIGTERM);
  EXPECT_EQ(hmi->wait(10), 0);
  robot->signal(SIGTERM);
  robot->wait(10);
  const YAML::Node ff =
      YAML::LoadFile(sys.dir() + "/hmi_summary.yaml")["hmi_agent"]["force_feedback"];
  EXPECT_GT(ff["rejected_other_session"].as<std::uint64_t>(), 100U);
}

}  // namespace
}  // namespace satyrr::testing
