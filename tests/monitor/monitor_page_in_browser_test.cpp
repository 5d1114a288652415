// The web monitor in a real browser: robot_agent (simulated), satyrr_monitor and later
// hmi_agent as processes; headless Chromium loads the page, which renders the server-sent
// events with its own JavaScript (`?frames=N`: the page closes its event stream after N
// updates, so --virtual-time-budget lets Chromium settle and dump the DOM). Asserted: the
// safety state and the velocity shown change as the robot arms and drives, and both link
// directions are shown. A screenshot of the driving robot's page is kept in the build tree.
#include <gtest/gtest.h>
#include <satyrr_msgs/Common.h>
#include <satyrr_msgs/wire.hpp>

#include <unistd.h>

#include <cmath>
#include <regex>
#include <string>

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

// What the page shows (text of the element with id `id`), "" when absent.
std::string shown(const std::string& dom, const std::string& id) {
  const std::regex re("id=\"" + id + "\"[^>]*>([^<]*)<");
  std::smatch m;
  return std::regex_search(dom, m, re) ? m[1].str() : std::string();
}

struct Page {
  std::string dom;
  std::string state, reason, velocity, frames;
};

// Loads the page in headless Chromium until it has rendered `frames` updates; the DOM then,
// and a screenshot when `screenshot` is not empty (a second load).
Page load_page(const std::string& chromium, const std::string& dir, const std::string& tag, int frames,
               const std::string& screenshot = "") {
  const std::string url = "http://127.0.0.1:" + std::to_string(kPort) + "/?frames=" + std::to_string(frames);
  const std::vector<std::string> common = {"--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                                           "--user-data-dir=" + dir + "/chromium_profile", "--window-size=1500,1000",
                                           "--virtual-time-budget=1000"};
  std::vector<std::string> args = common;
  args.push_back("--dump-dom");
  args.push_back(url);
  ChildProcess dump(chromium, args, dir + "/" + tag);
  const auto rc = dump.wait(90);
  EXPECT_TRUE(rc.has_value() && *rc == 0) << "chromium --dump-dom failed: " << dump.stderr_text();
  Page p;
  p.dom = dump.stdout_text();
  p.state = shown(p.dom, "safety_state");
  p.reason = shown(p.dom, "safety_reason");
  p.velocity = shown(p.dom, "velocity_mps");
  const std::regex fr("data-frames=\"([0-9]+)\"");
  std::smatch m;
  if (std::regex_search(p.dom, m, fr)) p.frames = m[1].str();
  if (!screenshot.empty()) {
    args = common;
    args.push_back("--screenshot=" + screenshot);
    args.push_back(url);
    ChildProcess shot(chromium, args, dir + "/" + tag + "_shot");
    const auto src = shot.wait(90);
    EXPECT_TRUE(src.has_value() && *src == 0) << "chromium --screenshot failed: " << shot.stderr_text();
  }
  return p;
}

double number_or_nan(const std::string& s) {
  try {
    return std::stod(s);
  } catch (...) {
    return std::nan("");
  }
}

TEST(MonitorPageInBrowser, when_robot_arms_and_drives_expect_shown_safety_state_and_velocity_to_change) {
  const std::string chromium = chromium_path();
  if (chromium.empty()) GTEST_SKIP() << "chromium not installed (deploy/install-deps.sh installs it): browser test skipped";

  SystemFixture fx(SATYRR_TEST_DOMAIN_ID);
  auto robot = fx.start_robot();
  ChildProcess monitor(SATYRR_MONITOR, {"-c", SATYRR_CONFIG_DIR "/monitor.yaml", "--domain-id",
                                        std::to_string(SATYRR_TEST_DOMAIN_ID), "--port", std::to_string(kPort)},
                       fx.dir() + "/monitor");
  ASSERT_GE(fx.wait_state(satyrr::wire::SAFETY_STATE_BALANCING, 20.0).t_s, 0.0) << "the robot never balanced";

  // Before any HMI: balancing, standing still.
  const Page before = load_page(chromium, fx.dir(), "before", 20);
  EXPECT_EQ(before.frames, "20") << before.dom;
  EXPECT_EQ(before.state, "BALANCING") << before.dom;
  const double v_before = number_or_nan(before.velocity);
  EXPECT_LT(std::abs(v_before), 0.05) << "velocity shown: '" << before.velocity << "'";
  const std::string lc_before = shown(before.dom, "lc_received");
  EXPECT_TRUE(lc_before == "-" || lc_before == "0") << "no HMI yet, yet commands received: '" << lc_before << "'";

  // The scripted operator arms and drives at 0.5 m/s.
  auto hmi = fx.start_hmi(SystemFixture::scripted_speed(0.5));
  const auto driving = fx.observer().wait_robot(
      [](const satyrr::testing::RobotStateRecord& r) {
        return r.state == satyrr::wire::SAFETY_STATE_TELEOPERATED && r.velocity_mps > 0.35;
      },
      30.0);
  ASSERT_GE(driving.t_s, 0.0) << "the robot never drove teleoperated above 0.35 m/s";

  const std::string screenshot = std::string(SATYRR_ARTEFACT_DIR) + "/monitor_page_driving.png";
  const Page after = load_page(chromium, fx.dir(), "after", 40, screenshot);
  EXPECT_EQ(after.state, "TELEOPERATED") << after.dom;
  EXPECT_NE(after.state, before.state);
  const double v_after = number_or_nan(after.velocity);
  EXPECT_GT(v_after, 0.25) << "velocity shown: '" << after.velocity << "'";
  EXPECT_GT(v_after - v_before, 0.2);
  // Both link directions: the robot's view of the command link, the HMI's of the state link.
  const double lc = number_or_nan(shown(after.dom, "lc_received"));
  const double ls = number_or_nan(shown(after.dom, "ls_received"));
  EXPECT_GT(lc, 100.0) << "robot's LinkStats (HMI -> robot) not shown";
  EXPECT_GT(ls, 100.0) << "HMI's LinkStats (robot -> HMI) not shown";
  EXPECT_NE(shown(after.dom, "command_mode").find("velocity"), std::string::npos) << after.dom;
  EXPECT_EQ(access(screenshot.c_str(), R_OK), 0) << "no screenshot at " << screenshot;
  std::printf("monitor_page_in_browser_test: screenshot %s\n", screenshot.c_str());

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
