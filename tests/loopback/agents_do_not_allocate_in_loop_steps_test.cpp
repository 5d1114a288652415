// Whole-system test: no heap allocation in any loop step of either agent. Both agents run
// with the allocation counter preloaded (tests/support, satyrr/testing/alloc_counter.h) for
// ~10 s of loopback teleoperation; each one's loop thread must make zero malloc / operator
// new calls after its first step (the step publishes too: the DDS writes are held to the
// rule), with in-agent recording on: the loop serialises what it writes into its ring
// (recorder::RecordTap), held to the same rule. Positive control in the same test: the counter,
// preloaded the same way into a program whose LoopThread allocates once on purpose, reports that
// allocation.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "satyrr/testing/process.hpp"

namespace {

using satyrr::testing::ChildProcess;

std::vector<std::string> preloaded(const std::string& report_prefix, const std::string& program,
                                   std::vector<std::string> args) {
  std::vector<std::string> out = {"LD_PRELOAD=" SATYRR_ALLOC_COUNTER_LIB,
                                  "SATYRR_ALLOC_COUNTER_REPORT=" + report_prefix + "-%p.yaml",
                                  program};
  out.insert(out.end(), args.begin(), args.end());
  return out;
}

YAML::Node report_of(const std::string& report_prefix, const ChildProcess& p) {
  // /usr/bin/env execs the program in the same process: the report carries its pid.
  return YAML::LoadFile(report_prefix + "-" + std::to_string(p.pid()) + ".yaml")["alloc_counter"];
}

std::string events_of(const YAML::Node& r) {
  YAML::Emitter e;
  e << r["events"];
  return e.c_str();
}

TEST(AgentAllocations,
     loop_steps_of_both_agents_make_no_heap_allocation_over_10s_of_teleoperation) {
  const std::string dir = satyrr::testing::make_temp_dir("alloc-agents");
  const std::string domain = std::to_string(SATYRR_TEST_DOMAIN_ID);

  // Positive control: a deliberate allocation in cycle 100 of a real LoopThread is counted.
  {
    ChildProcess probe("/usr/bin/env",
                       preloaded(dir + "/probe", SATYRR_ALLOC_COUNTER_PROBE, {"300", "100"}),
                       dir + "/probe");
    ASSERT_EQ(probe.wait(30).value_or(-1), 0) << probe.stderr_text();
    const YAML::Node r = report_of(dir + "/probe", probe);
    ASSERT_TRUE(r) << "no report from the probe";
    ASSERT_EQ(r["step_allocations"].as<int>(), 1) << "the counter misses a loop-step allocation";
  }

  ChildProcess robot(
      "/usr/bin/env",
      preloaded(dir + "/robot-alloc", SATYRR_ROBOT_AGENT,
                {"-c", SATYRR_CONFIG_DIR "/robot.yaml", "--domain-id", domain, "--duration", "14",
                 "-q", "--summary-file", dir + "/robot.yaml", "--state-dir", dir, "--set",
                 "recording.enabled=true", "--set", "recording.dir=" + dir + "/bags"}),
      dir + "/robot");
  ChildProcess hmi(
      "/usr/bin/env",
      preloaded(dir + "/hmi-alloc", SATYRR_HMI_AGENT,
                {"-c", SATYRR_CONFIG_DIR "/hmi.yaml", "--domain-id", domain, "--duration", "12",
                 "-q", "--summary-file", dir + "/hmi.yaml", "--set", "recording.enabled=true",
                 "--set", "recording.dir=" + dir + "/bags"}),
      dir + "/hmi");
  const auto hmi_rc = hmi.wait(40);
  const auto robot_rc = robot.wait(40);
  ASSERT_TRUE(hmi_rc && robot_rc) << "an agent did not stop";
  ASSERT_EQ(*hmi_rc, 0) << hmi.stderr_text();
  ASSERT_EQ(*robot_rc, 0) << robot.stderr_text();

  // Both recorded (what their loops wrote went through the rings), nothing dropped.
  EXPECT_NE(robot.stderr_text().find("robot_agent: recording closed:"), std::string::npos)
      << robot.stderr_text();
  EXPECT_NE(robot.stderr_text().find(" 0 dropped"), std::string::npos) << robot.stderr_text();
  EXPECT_NE(hmi.stderr_text().find("hmi_agent: recording closed:"), std::string::npos)
      << hmi.stderr_text();
  EXPECT_NE(hmi.stderr_text().find(" 0 dropped"), std::string::npos) << hmi.stderr_text();

  // The loops did teleoperate: commands flowed and were used.
  const YAML::Node rs = YAML::LoadFile(dir + "/robot.yaml")["robot_agent"];
  const YAML::Node hs = YAML::LoadFile(dir + "/hmi.yaml")["hmi_agent"];
  EXPECT_GT(rs["commands"]["used_by_loop"].as<std::uint64_t>(), 6000U);
  EXPECT_GT(hs["robot_states_received"].as<std::uint64_t>(), 8000U);

  struct Agent {
    const char* name;
    YAML::Node report;
    int min_steps;
  };
  for (const Agent& a : {Agent{"robot_agent", report_of(dir + "/robot-alloc", robot), 833 * 10},
                         Agent{"hmi_agent", report_of(dir + "/hmi-alloc", hmi), 1000 * 10}}) {
    SCOPED_TRACE(a.name);
    ASSERT_TRUE(a.report) << "no allocation report";
    EXPECT_EQ(a.report["marked_threads"].as<int>(), 1) << "one loop thread per agent";
    EXPECT_GE(a.report["marked_steps"].as<int>(), a.min_steps);
    EXPECT_EQ(a.report["step_allocations"].as<std::uint64_t>(), 0U)
        << a.report["step_bytes"].as<std::uint64_t>()
        << " bytes; first ones: " << events_of(a.report);
    EXPECT_EQ(a.report["step_frees"].as<std::uint64_t>(), 0U);
    EXPECT_GT(a.report["unmarked_allocations"].as<std::uint64_t>(), 0U)
        << "the counter saw the rest of the process";
  }
}

}  // namespace
