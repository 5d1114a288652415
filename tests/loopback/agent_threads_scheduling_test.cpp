// Whole-system test: the scheduling of every thread of both agents, read from the kernel
// while they teleoperate, against the design (satyrr/agent/dds_setup_thread.hpp):
//   main thread (status, set-up)  SCHED_OTHER, the process's CPUs
//   loop thread "satyrr.loop"     SCHED_FIFO realtime.sched_fifo_priority, realtime.cpu_affinity
//   every other thread            Fast DDS's, "satyrr.dds": SCHED_FIFO
//                                 realtime.dds_sched_fifo_priority, the process's CPUs
// Read twice, after discovery and later, so a thread Fast DDS starts late (its log thread,
// or one started from the loop thread) shows up. It fails, never skips, when SCHED_FIFO was
// refused (this machine's tests run as root).
#include <gtest/gtest.h>
#include <sched.h>

#include <chrono>
#include <set>
#include <string>
#include <thread>

#include "satyrr/testing/process.hpp"
#include "satyrr/testing/thread_sched.hpp"

namespace {

using satyrr::testing::ChildProcess;
using satyrr::testing::describe;
using satyrr::testing::ThreadSched;

constexpr int kLoopPriority = 80;  // deploy/config/{robot,hmi}.yaml
constexpr int kDdsPriority = 70;

struct Expected {
  const char* agent;
  int loop_cpu;
};

void check_threads(const ChildProcess& p, const Expected& e, const std::set<int>& process_cpus) {
  SCOPED_TRACE(e.agent);
  const auto threads = satyrr::testing::read_thread_sched(p.pid());
  int loops = 0, dds = 0;
  for (const ThreadSched& t : threads) {
    if (!t.read_ok) continue;  // ended while read
    SCOPED_TRACE(describe(t));
    if (t.tid == p.pid()) {
      EXPECT_EQ(t.policy, SCHED_OTHER) << "main thread";
      EXPECT_EQ(t.cpus, process_cpus) << "main thread";
    } else if (t.name == "satyrr.loop") {
      ++loops;
      EXPECT_EQ(t.policy, SCHED_FIFO) << "loop thread";
      EXPECT_EQ(t.priority, kLoopPriority) << "loop thread";
      EXPECT_EQ(t.cpus, std::set<int>{e.loop_cpu}) << "loop thread: realtime.cpu_affinity";
    } else {
      ++dds;
      EXPECT_EQ(t.name, "satyrr.dds") << "a thread not made on the DDS set-up thread";
      EXPECT_EQ(t.policy, SCHED_FIFO) << "DDS thread";
      EXPECT_EQ(t.priority, kDdsPriority) << "DDS thread";
      EXPECT_EQ(t.cpus, process_cpus) << "DDS thread: the process's CPUs";
    }
  }
  EXPECT_EQ(loops, 1);
  // Fast DDS 2.9.1, UDPv4 (satyrr_loopback): the event thread, a receive thread per locator
  // (metatraffic multicast and unicast, user unicast), the log thread, ... (6 seen).
  EXPECT_GE(dds, 5);
}

TEST(AgentThreads, every_thread_of_both_agents_has_the_designed_policy_priority_and_cpus) {
  const std::set<int> process_cpus = satyrr::testing::own_cpus();
  ASSERT_GE(process_cpus.size(), 2U) << "the test pins the two loops to different CPUs";
  const int robot_cpu = *process_cpus.rbegin();
  const int hmi_cpu = *process_cpus.begin();
  const std::string dir = satyrr::testing::make_temp_dir("threads");
  const std::string domain = std::to_string(SATYRR_TEST_DOMAIN_ID);
  ChildProcess robot(
      SATYRR_ROBOT_AGENT,
      {"-c", SATYRR_CONFIG_DIR "/robot.yaml", "--domain-id", domain, "--duration", "12", "-q",
       "--state-dir", dir, "--set", "realtime.cpu_affinity=[" + std::to_string(robot_cpu) + "]"},
      dir + "/robot");
  ChildProcess hmi(SATYRR_HMI_AGENT,
                   {"-c", SATYRR_CONFIG_DIR "/hmi.yaml", "--domain-id", domain, "--duration", "10",
                    "-q", "--set", "realtime.cpu_affinity=[" + std::to_string(hmi_cpu) + "]"},
                   dir + "/hmi");
  for (double at_s : {4.0, 8.0}) {
    std::this_thread::sleep_until(std::chrono::steady_clock::now() + std::chrono::seconds(4));
    SCOPED_TRACE("at " + std::to_string(at_s) + " s");
    check_threads(robot, {"robot_agent", robot_cpu}, process_cpus);
    check_threads(hmi, {"hmi_agent", hmi_cpu}, process_cpus);
  }
  const auto hmi_rc = hmi.wait(30);
  const auto robot_rc = robot.wait(30);
  ASSERT_TRUE(hmi_rc && robot_rc) << "an agent did not stop";
  EXPECT_EQ(*hmi_rc, 0) << hmi.stderr_text();
  EXPECT_EQ(*robot_rc, 0) << robot.stderr_text();
  EXPECT_EQ(robot.stderr_text().find("refused"), std::string::npos) << robot.stderr_text();
  EXPECT_EQ(hmi.stderr_text().find("refused"), std::string::npos) << hmi.stderr_text();
}

}  // namespace
