// Whole-system test of the link monitor: both agents over UDPv4 loopback, each dropping 5 %
// of the DATA it sends in its own transport (Fast DDS test_UDPv4Transport, test config only).
// Each monitor must report the loss it suffers within 0.5 percentage points, measure the RTT,
// and estimate a clock offset near zero (one machine, one clock).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "satyrr/testing/process.hpp"

namespace {

using satyrr::testing::ChildProcess;

TEST(LinkMonitorLoopback,
     when_5_percent_is_dropped_each_way_expect_monitors_to_report_it_within_half_a_point) {
  const std::string dir = satyrr::testing::make_temp_dir("linkloss");
  const std::string domain = std::to_string(SATYRR_TEST_DOMAIN_ID);
  ChildProcess robot(
      SATYRR_ROBOT_AGENT,
      {"-c", SATYRR_TEST_CONFIG_DIR "/robot_drop5.yaml", "--domain-id", domain, "--duration", "17",
       "-q", "--summary-file", dir + "/robot.yaml", "--state-dir", dir},
      dir + "/robot");
  ChildProcess hmi(SATYRR_HMI_AGENT,
                   {"-c", SATYRR_TEST_CONFIG_DIR "/hmi_drop5.yaml", "--domain-id", domain,
                    "--duration", "16", "-q", "--summary-file", dir + "/hmi.yaml"},
                   dir + "/hmi");
  ASSERT_EQ(hmi.wait(40), 0) << hmi.stderr_text();
  ASSERT_EQ(robot.wait(40), 0) << robot.stderr_text();
  const YAML::Node h = YAML::LoadFile(dir + "/hmi.yaml")["hmi_agent"]["link"];
  const YAML::Node r = YAML::LoadFile(dir + "/robot.yaml")["robot_agent"]["link"];

  // Commands (HMI -> robot), measured by the robot's monitor.
  const double robot_loss = r["loss_percent_total"].as<double>();
  EXPECT_GT(r["received"].as<double>(), 12000.0);
  EXPECT_NEAR(robot_loss, 5.0, 0.5) << "robot's monitor: lost " << r["lost"] << " of "
                                    << r["received"].as<double>() + r["lost"].as<double>();
  // States (robot -> HMI), measured by the HMI's monitor.
  const double hmi_loss = h["loss_percent_total"].as<double>();
  EXPECT_GT(h["received"].as<double>(), 10000.0);
  EXPECT_NEAR(hmi_loss, 5.0, 0.5) << "HMI's monitor: lost " << h["lost"];

  EXPECT_TRUE(h["rtt_total"]["valid"].as<bool>());
  EXPECT_GT(h["rtt_total"]["count"].as<int>(), 5000);
  EXPECT_GT(h["rtt_total"]["p50_ms"].as<double>(), 0.0);
  EXPECT_EQ(h["one_way_method"].as<std::string>(), "offset_estimate");
  ASSERT_TRUE(h["clock_offset_valid"].as<bool>());
  EXPECT_LT(std::abs(h["clock_offset_ms"].as<double>()), 0.2);
  // The robot adopts the HMI's estimate (opposite sign) for its own one-way latency.
  ASSERT_TRUE(r["clock_offset_valid"].as<bool>());
  EXPECT_LT(std::abs(r["clock_offset_ms"].as<double>()), 0.2);
  EXPECT_TRUE(r["one_way_total"]["valid"].as<bool>());
}

}  // namespace
