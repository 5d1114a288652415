// The allocation counter preloaded into another program (as the agents will be): a real
// LoopThread's deliberate allocation is reported in the YAML file; without it the report
// shows zero; without the library the hooks stay unbound and the program runs as usual.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "satyrr/testing/process.hpp"

namespace {

using satyrr::testing::ChildProcess;

struct ProbeRun {
  int status = -1;
  std::string out;
  YAML::Node report;
};

ProbeRun run_probe(const std::string& dir, const std::string& tag, const std::string& alloc_at,
                   bool preload) {
  const std::string report = dir + "/" + tag + "-%p.yaml";
  std::vector<std::string> args;
  if (preload) {
    args = {"LD_PRELOAD=" SATYRR_ALLOC_COUNTER_LIB, "SATYRR_ALLOC_COUNTER_REPORT=" + report};
  }
  args.insert(args.end(), {SATYRR_ALLOC_COUNTER_PROBE, "300", alloc_at});
  ChildProcess p("/usr/bin/env", args, dir + "/" + tag);
  ProbeRun r;
  r.status = p.wait(30).value_or(-1);
  r.out = p.stdout_text();
  if (preload) {
    const std::string file = dir + "/" + tag + "-" + std::to_string(p.pid()) + ".yaml";
    r.report = YAML::LoadFile(file)["alloc_counter"];
  }
  return r;
}

TEST(AllocCounterPreload,
     deliberate_allocation_in_a_loop_step_is_reported_and_main_thread_allocations_are_not) {
  const std::string dir = satyrr::testing::make_temp_dir("alloc-preload");
  // /usr/bin/env execs the probe in the same process: the report carries the child's pid.
  const ProbeRun r = run_probe(dir, "positive", "100", true);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("hooks: bound"), std::string::npos) << r.out;
  ASSERT_TRUE(r.report) << "no report";
  EXPECT_EQ(r.report["marked_threads"].as<int>(), 1);
  EXPECT_GE(r.report["marked_steps"].as<int>(), 300);
  EXPECT_EQ(r.report["step_allocations"].as<int>(), 1);
  EXPECT_EQ(r.report["step_bytes"].as<int>(), 48);
  ASSERT_EQ(r.report["events"].size(), 1U);
  EXPECT_EQ(r.report["events"][0]["step"].as<int>(), 101) << "cycle 100 is the thread's step 101";
  EXPECT_EQ(
      r.report["events"][0]["caller"].as<std::string>().rfind(SATYRR_ALLOC_COUNTER_PROBE "+0x", 0),
      0U)
      << "the caller is the probe's code that allocated: "
      << r.report["events"][0]["caller"].as<std::string>();
  EXPECT_GT(r.report["unmarked_allocations"].as<int>(), 100) << "the main thread's churn";
}

TEST(AllocCounterPreload, allocation_free_loop_reports_zero) {
  const std::string dir = satyrr::testing::make_temp_dir("alloc-preload");
  const ProbeRun r = run_probe(dir, "negative", "-1", true);
  ASSERT_EQ(r.status, 0) << r.out;
  ASSERT_TRUE(r.report) << "no report";
  EXPECT_GE(r.report["marked_steps"].as<int>(), 300);
  EXPECT_EQ(r.report["step_allocations"].as<int>(), 0);
  EXPECT_EQ(r.report["events"].size(), 0U);
}

TEST(AllocCounterPreload, without_the_library_the_hooks_are_unbound_and_the_loop_runs) {
  const std::string dir = satyrr::testing::make_temp_dir("alloc-preload");
  const ProbeRun r = run_probe(dir, "absent", "100", false);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("hooks: absent"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cycles: 3"), std::string::npos) << r.out;
}

}  // namespace
