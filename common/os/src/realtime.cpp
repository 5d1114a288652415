#include "satyrr/common/realtime.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <string>

namespace satyrr {

static_assert(RealtimeConfig::kMaxCpu == CPU_SETSIZE - 1, "RealtimeConfig::kMaxCpu must match CPU_SETSIZE");

namespace {

void set_timer_slack(std::vector<std::string>& warnings) {
  if (prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL) != 0) {
    warnings.push_back(std::string("timer slack not set: ") + std::strerror(errno));
  }
}

// A runaway SCHED_FIFO thread gets SIGXCPU at the soft limit and SIGKILL at the hard one,
// instead of starving a 2-core machine (the limit is the process's, counted per thread).
void set_fifo(int priority, double rttime_limit_s, const char* what, std::vector<std::string>& warnings) {
  const auto soft_us = static_cast<rlim_t>(std::llround(rttime_limit_s * 1e6));
  rlimit lim{soft_us, soft_us + 100'000};
  if (setrlimit(RLIMIT_RTTIME, &lim) != 0) {
    warnings.push_back(std::string("RLIMIT_RTTIME not set: ") + std::strerror(errno));
  }
  sched_param sp{};
  sp.sched_priority = priority;
  const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
  if (rc != 0) warnings.push_back(std::string(what) + " SCHED_FIFO " + std::to_string(priority) + " refused: " + std::strerror(rc));
}

}  // namespace

std::vector<std::string> apply_realtime(const RealtimeConfig& cfg) {
  std::vector<std::string> warnings;
  set_timer_slack(warnings);
  if (!cfg.cpu_affinity.empty()) {
    cpu_set_t set;
    CPU_ZERO(&set);
    for (int cpu : cfg.cpu_affinity) CPU_SET(cpu, &set);
    const int rc = pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
    if (rc != 0) warnings.push_back(std::string("CPU affinity refused: ") + std::strerror(rc));
  }
  if (cfg.lock_memory && mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    warnings.push_back(std::string("mlockall refused: ") + std::strerror(errno));
  }
  if (cfg.sched_fifo_priority > 0) set_fifo(cfg.sched_fifo_priority, cfg.rttime_limit_s, "loop thread", warnings);
  return warnings;
}

std::vector<std::string> apply_dds_realtime(const RealtimeConfig& cfg) {
  std::vector<std::string> warnings;
  set_timer_slack(warnings);
  if (cfg.dds_sched_fifo_priority > 0) {
    set_fifo(cfg.dds_sched_fifo_priority, cfg.rttime_limit_s, "DDS threads", warnings);
  }
  return warnings;
}

}  // namespace satyrr
