// The web monitor in a real browser: robot_agent (simulated), satyrr_monitor and later
// hmi_agent as processes; one headless Chromium (Debian's chromium) holds the page open while
// the robot first balances and is then armed and driven, read through the DevTools protocol
// by tests/monitor/cdp_page_probe.py (Python standard library; nothing fetched at test time).
// The page renders the server-sent events with its own JavaScript; asserted: the safety state
// and the velocity shown change as the robot arms and drives, both link directions are shown,
// the velocity chart's y-axis labels are all different (enough digits); the screenshot of
// the driving robot's page is kept in the build tree.
//
// Why one long-lived page (the test's first form, `chromium --dump-dom --virtual-time-budget`
// once per look, failed 4 of 5 runs late in its history): DESIGN note in tests/monitor/
// CMakeLists.txt.
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <satyrr_msgs/wire.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../loopback/system_fixture.hpp"

namespace {

using satyrr::testing::ChildProcess;
using satyrr::testing::SystemFixture;

constexpr int kPort = 18000 + SATYRR_TEST_DOMAIN_ID;

std::string chromium_path() {
  for (const char* p : {"/usr/bin/chromium", "/usr/bin/chromium-browser"}) {
    if (access(p, X_OK) == 0) return p;
  }
  return "";
}

struct Reading {
  double t_s = -1;
  int frames = 0;
  std::string state, reason, velocity, lc_received, ls_received, command_mode;
  std::vector<std::string> velocity_axis;
};

double number_or_nan(const std::string& s) {
  try {
    return std::stod(s);
  } catch (...) {
    return std::nan("");
  }
}

// The probe's readings so far (one JSON object a line; JSON is YAML).
std::vector<Reading> readings(const std::string& out) {
  std::vector<Reading> v;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    YAML::Node n;
    try {
      n = YAML::Load(line);
    } catch (const YAML::Exception&) {
      continue;
    }
    if (!n.IsMap() || !n["frames"]) continue;
    Reading r;
    const auto s = [&](const char* k) {
      return n[k] && !n[k].IsNull() ? n[k].as<std::string>() : std::string();
    };
    r.t_s = n["t_s"].as<double>();
    r.frames = n["frames"].as<int>();
    r.state = s("state");
    r.reason = s("reason");
    r.velocity = s("velocity");
    r.lc_received = s("lc_received");
    r.ls_received = s("ls_received");
    r.command_mode = s("command_mode");
    for (const auto& l : n["velocity_axis"]) r.velocity_axis.push_back(l.as<std::string>());
    v.push_back(r);
  }
  return v;
}

TEST(MonitorPageInBrowser,
     when_robot_arms_and_drives_expect_shown_safety_state_and_velocity_to_change) {
  const std::string chromium = chromium_path();
  ASSERT_FALSE(chromium.empty()) << "chromium not installed (deploy/install-deps.sh installs it)";

  SystemFixture fx(SATYRR_TEST_DOMAIN_ID);
  auto robot = fx.start_robot();
  ChildProcess monitor(SATYRR_MONITOR,
                       {"-c", SATYRR_CONFIG_DIR "/monitor.yaml", "--domain-id",
                        std::to_string(SATYRR_TEST_DOMAIN_ID), "--port", std::to_string(kPort)},
                       fx.dir() + "/monitor");
  ASSERT_GE(fx.wait_state(satyrr::wire::SAFETY_STATE_BALANCING, 20.0).t_s, 0.0)
      << "the robot never balanced";

  const std::string screenshot = std::string(SATYRR_ARTEFACT_DIR) + "/monitor_page_driving.png";
  ::unlink(screenshot.c_str());
  ChildProcess probe("/usr/bin/python3",
                     {SATYRR_CDP_PROBE, "--chromium", chromium, "--url",
                      "http://127.0.0.1:" + std::to_string(kPort) + "/", "--profile",
                      fx.dir() + "/chromium_profile", "--duration", "150", "--screenshot",
                      screenshot, "--until-state", "TELEOPERATED", "--until-velocity", "0.35"},
                     fx.dir() + "/probe");

  // Before any HMI: the page live (20 updates rendered), balancing, standing still.
  Reading before;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(100);
  while (std::chrono::steady_clock::now() < give_up) {
    const auto r = readings(probe.stdout_text());
    if (!r.empty() && r.back().frames >= 20) {
      before = r.back();
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  ASSERT_GE(before.frames, 20) << "the page rendered no 20 updates: " << probe.stdout_text()
                               << probe.stderr_text();
  EXPECT_EQ(before.state, "BALANCING");
  const double v_before = number_or_nan(before.velocity);
  EXPECT_LT(std::abs(v_before), 0.05) << "velocity shown: '" << before.velocity << "'";
  EXPECT_TRUE(before.lc_received == "-" || before.lc_received == "0")
      << "no HMI yet, yet commands received: '" << before.lc_received << "'";

  // The scripted operator arms and drives at 0.5 m/s; the probe stops once the page shows it.
  auto hmi = fx.start_hmi(SystemFixture::scripted_speed(0.5));
  const auto prc = probe.wait(180);
  ASSERT_TRUE(prc.has_value()) << "the probe did not finish";
  ASSERT_EQ(*prc, 0) << probe.stderr_text();
  const auto all = readings(probe.stdout_text());
  ASSERT_FALSE(all.empty());
  const Reading& after = all.back();
  EXPECT_EQ(after.state, "TELEOPERATED") << probe.stdout_text();
  EXPECT_NE(after.state, before.state);
  const double v_after = number_or_nan(after.velocity);
  EXPECT_GT(v_after, 0.25) << "velocity shown: '" << after.velocity << "'";
  EXPECT_GT(v_after - v_before, 0.2);
  EXPECT_GT(after.frames, before.frames);
  // Both link directions: the robot's view of the command link, the HMI's of the state link.
  EXPECT_GT(number_or_nan(after.lc_received), 100.0)
      << "robot's LinkStats (HMI -> robot) not shown";
  EXPECT_GT(number_or_nan(after.ls_received), 100.0) << "HMI's LinkStats (robot -> HMI) not shown";
  EXPECT_NE(after.command_mode.find("velocity"), std::string::npos) << after.command_mode;
  // The velocity chart's y axis: labels drawn, none repeated ("0.5 / 0.5 / 0.51" before).
  ASSERT_GE(after.velocity_axis.size(), 2U) << probe.stdout_text();
  const std::set<std::string> distinct(after.velocity_axis.begin(), after.velocity_axis.end());
  EXPECT_EQ(distinct.size(), after.velocity_axis.size())
      << "repeated y-axis labels: " << probe.stdout_text();
  EXPECT_EQ(access(screenshot.c_str(), R_OK), 0) << "no screenshot at " << screenshot;
  std::printf("monitor_page_in_browser_test: screenshot %s (page up after %.1f s of probing)\n",
              screenshot.c_str(), all.front().t_s);

  hmi->signal(SIGTERM);
  EXPECT_TRUE(hmi->wait(20).has_value());
  monitor.signal(SIGTERM);
  const auto mrc = monitor.wait(20);
  ASSERT_TRUE(mrc.has_value()) << "satyrr_monitor did not stop on SIGTERM";
  EXPECT_EQ(*mrc, 0) << monitor.stderr_text();
  EXPECT_NE(monitor.stdout_text().find("0 writers"), std::string::npos) << monitor.stdout_text();
  robot->signal(SIGTERM);
  EXPECT_TRUE(robot->wait(20).has_value());
}

}  // namespace
