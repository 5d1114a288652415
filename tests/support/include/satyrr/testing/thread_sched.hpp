#pragma once
// The scheduling of every thread of a running process, read from the kernel
// (/proc/PID/task/*, sched_getscheduler / sched_getparam / sched_getaffinity per thread id),
// for tests that check it against the design (satyrr/agent/dds_setup_thread.hpp).
#include <sys/types.h>

#include <set>
#include <string>
#include <vector>

namespace satyrr::testing {

struct ThreadSched {
  pid_t tid = 0;
  std::string name;      // /proc/PID/task/TID/comm
  int policy = -1;       // SCHED_OTHER, SCHED_FIFO, ...
  int priority = 0;      // sched_param.sched_priority
  std::set<int> cpus;    // the CPUs the thread may run on
  bool read_ok = false;  // false: the thread ended while it was read
};

// The threads of `pid` (throws std::runtime_error when the process is gone).
std::vector<ThreadSched> read_thread_sched(pid_t pid);
// The CPUs the calling thread may run on (what an unpinned child thread inherits).
std::set<int> own_cpus();
std::string policy_name(int policy);
// "tid name FIFO 70 cpus {0,1}" for a failure message.
std::string describe(const ThreadSched& t);

}  // namespace satyrr::testing
