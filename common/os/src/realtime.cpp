#include "satyrr/common/realtime.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <string>

namespace satyrr {

static_assert(RealtimeConfig::kMaxCpu == CPU_SETSIZE - 1,
              "RealtimeConfig::kMaxCpu must match CPU_SETSIZE");

namespace {

void set_timer_slack(std::vector<std::string>& warnings) {
  if (prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL) != 0) {
    warnings.push_back(std::string("timer slack not set: ") + std::strerror(errno));
  }
}

// A runaway SCHED_FIFO thread gets SIGXCPU (not handled: the process ends) at the soft
// limit instead of starving a 2-core machine (the limit is the process's, counted per thread).
void set_fifo(int priority, double rttime_limit_s, const char* what,
              std::vector<std::string>& warnings) {
  set_rttime_limit(rttime_limit_s, warnings);
  sched_param sp{};
  sp.sched_priority = priority;
  const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
  if (rc != 0)
    warnings.push_back(std::string(what) + " SCHED_FIFO " + std::to_string(priority) +
                       " refused: " + std::strerror(rc));
}

}  // namespace

void set_rttime_limit(double limit_s, std::vector<std::string>& warnings) {
  const auto want_us = static_cast<rlim_t>(std::llround(limit_s * 1e6));
  rlim_t hard_us =
      static_cast<rlim_t>(std::llround(std::max(limit_s, kSetupRttimeLimitS) * 1e6)) + 100'000;
  rlimit cur{};
  // Without CAP_SYS_RESOURCE the hard limit can only come down (e.g. a unit's LimitRTTIME=).
  if (getrlimit(RLIMIT_RTTIME, &cur) == 0 && cur.rlim_max != RLIM_INFINITY &&
      cur.rlim_max < hard_us)
    hard_us = cur.rlim_max;
  const rlimit lim{std::min(want_us, hard_us), hard_us};
  if (setrlimit(RLIMIT_RTTIME, &lim) != 0) {
    warnings.push_back(std::string("RLIMIT_RTTIME not set: ") + std::strerror(errno));
  } else if (lim.rlim_cur < want_us) {
    warnings.push_back("RLIMIT_RTTIME " + std::to_string(limit_s) +
                       " s capped at the hard limit of " +
                       std::to_string(static_cast<double>(hard_us) * 1e-6) + " s");
  }
}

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
  if (cfg.sched_fifo_priority > 0)
    set_fifo(cfg.sched_fifo_priority, cfg.rttime_limit_s, "loop thread", warnings);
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
