// The DDS set-up thread (satyrr/agent/dds_setup_thread.hpp): `make` runs on a thread at the
// DDS threads' scheduling, so a thread made there inherits it; Fast DDS's log thread is
// started there, silently, and a later log entry (from any thread) starts no other thread.
// Its own process: the log thread is a process-wide singleton.
#include "satyrr/agent/dds_setup_thread.hpp"

#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fastdds/dds/log/Log.hpp>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "satyrr/common/realtime.hpp"

namespace {

std::vector<std::string> thread_names() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator("/proc/self/task")) {
    std::ifstream comm(e.path() / "comm");
    std::string n;
    std::getline(comm, n);
    names.push_back(n);
  }
  return names;
}

int count(const std::vector<std::string>& v, const std::string& s) {
  return static_cast<int>(std::count(v.begin(), v.end(), s));
}

satyrr::RealtimeConfig rt_config() {
  satyrr::RealtimeConfig rt;
  rt.sched_fifo_priority = 80;
  rt.dds_sched_fifo_priority = 70;
  return rt;
}

TEST(DdsSetupThread, a_thread_made_in_make_inherits_the_dds_priority_and_the_name) {
  int policy = -1, priority = -1, child_policy = -1, child_priority = -1;
  std::string child_name;
  const auto warnings = satyrr::agent::create_dds_entities(rt_config(), [&] {
    sched_param sp{};
    pthread_getschedparam(pthread_self(), &policy, &sp);
    priority = sp.sched_priority;
    std::thread child([&] {  // as Fast DDS makes its threads: default attributes
      sched_param csp{};
      pthread_getschedparam(pthread_self(), &child_policy, &csp);
      child_priority = csp.sched_priority;
      char name[16] = {};
      pthread_getname_np(pthread_self(), name, sizeof name);
      child_name = name;
    });
    child.join();
  });
  EXPECT_EQ(child_name, satyrr::agent::kDdsThreadName);
  if (warnings.empty()) {
    EXPECT_EQ(policy, SCHED_FIFO);
    EXPECT_EQ(priority, 70);
    EXPECT_EQ(child_policy, SCHED_FIFO);
    EXPECT_EQ(child_priority, 70);
  } else {  // no real-time rights here: refused, as a warning, and the thread stays normal
    ASSERT_EQ(warnings.size(), 1U);
    EXPECT_NE(warnings[0].find("DDS threads SCHED_FIFO 70 refused"), std::string::npos)
        << warnings[0];
    EXPECT_EQ(child_policy, SCHED_OTHER);
  }
  // The caller's own scheduling is untouched.
  int own = -1;
  sched_param sp{};
  pthread_getschedparam(pthread_self(), &own, &sp);
  EXPECT_EQ(own, SCHED_OTHER);
}

// RLIMIT_RTTIME guards a runaway real-time step: set-up (participant creation, with DDS
// Security's certificate checks) runs under the set-up limit, the step limit comes back after.
TEST(DdsSetupThread, make_runs_under_the_setup_rttime_limit_and_the_step_limit_is_restored_after) {
  satyrr::RealtimeConfig rt = rt_config();
  rt.rttime_limit_s = 0.25;
  rlimit during{};
  satyrr::agent::create_dds_entities(rt, [&] { getrlimit(RLIMIT_RTTIME, &during); });
  rlimit after{};
  getrlimit(RLIMIT_RTTIME, &after);
  EXPECT_EQ(during.rlim_cur, static_cast<rlim_t>(satyrr::kSetupRttimeLimitS * 1e6));
  EXPECT_EQ(after.rlim_cur, static_cast<rlim_t>(250'000));
  // Without a real-time DDS thread there is nothing to guard: the limit is left alone.
  rt.dds_sched_fifo_priority = 0;
  rlimit during_other{};
  satyrr::agent::create_dds_entities(rt, [&] { getrlimit(RLIMIT_RTTIME, &during_other); });
  EXPECT_EQ(during_other.rlim_cur, after.rlim_cur);
}

// Under a unit's lower hard limit (LimitRTTIME=, which the process cannot raise) the limits are
// capped at it, with a warning, and the step limit is still set. In a child: a hard limit
// only comes down.
TEST(DdsSetupThread, under_a_lower_hard_rttime_limit_the_limits_are_capped_with_a_warning) {
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const rlimit unit{1'000'000, 1'000'000};
    if (setrlimit(RLIMIT_RTTIME, &unit) != 0) _exit(10);
    std::vector<std::string> w;
    satyrr::set_rttime_limit(0.5, w);
    rlimit step{};
    getrlimit(RLIMIT_RTTIME, &step);
    if (!w.empty() || step.rlim_cur != 500'000 || step.rlim_max != 1'000'000) _exit(11);
    satyrr::set_rttime_limit(satyrr::kSetupRttimeLimitS, w);
    rlimit setup{};
    getrlimit(RLIMIT_RTTIME, &setup);
    if (w.size() != 1 || w[0].find("capped at the hard limit") == std::string::npos) _exit(12);
    if (setup.rlim_cur != 1'000'000) _exit(13);
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0)
      << "10: could not lower the hard limit, 11: step limit, 12: no warning, 13: cap";
}

TEST(DdsSetupThread, what_make_throws_reaches_the_caller) {
  EXPECT_THROW(satyrr::agent::create_dds_entities(
                   rt_config(), [] { throw std::runtime_error("no participant"); }),
               std::runtime_error);
}

TEST(DdsSetupThread,
     fast_dds_log_thread_starts_there_silently_and_a_later_log_entry_starts_no_thread) {
  using eprosima::fastdds::dds::Log;
  // Earlier tests of this process ran create_dds_entities: the log thread may exist; in a
  // fresh process (this test alone) it appears now.
  const int before = count(thread_names(), satyrr::agent::kDdsThreadName);
  ::testing::internal::CaptureStdout();
  satyrr::agent::create_dds_entities(rt_config(), [] {});
  const int after = count(thread_names(), satyrr::agent::kDdsThreadName);
  EXPECT_EQ(after, 1) << "one thread outlives the set-up thread: Fast DDS's log thread (" << before
                      << " before)";
  // A later entry, logged from this (SCHED_OTHER) thread, is printed by that thread and
  // starts none of its own.
  Log::QueueLog("satyrr test entry", Log::Context{__FILE__, __LINE__, __func__, "satyrr.test"},
                Log::Kind::Error);
  Log::Flush();
  const std::string out = ::testing::internal::GetCapturedStdout();
  const auto names = thread_names();
  EXPECT_EQ(count(names, satyrr::agent::kDdsThreadName), 1);
  EXPECT_EQ(names.size(), 2U) << "main thread and the log thread";
  EXPECT_EQ(out.find("start"), std::string::npos) << "the start entry is filtered: " << out;
  EXPECT_NE(out.find("satyrr test entry"), std::string::npos) << "other categories pass: " << out;
}

}  // namespace
