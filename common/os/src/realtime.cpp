#include "satyrr/common/realtime.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>

#include <cerrno>
#include <cmath>
#include <cstring>

namespace satyrr {

static_assert(RealtimeConfig::kMaxCpu == CPU_SETSIZE - 1, "RealtimeConfig::kMaxCpu must match CPU_SETSIZE");

std::vector<std::string> apply_realtime(const RealtimeConfig& cfg) {
  std::vector<std::string> warnings;
  if (prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL) != 0) {
    warnings.push_back(std::string("timer slack not set: ") + std::strerror(errno));
  }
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
  if (cfg.sched_fifo_priority > 0) {
    // A runaway SCHED_FIFO loop gets SIGXCPU at the soft limit and SIGKILL at the hard one,
    // instead of starving a 2-core machine.
    const auto soft_us = static_cast<rlim_t>(std::llround(cfg.rttime_limit_s * 1e6));
    rlimit lim{soft_us, soft_us + 100'000};
    if (setrlimit(RLIMIT_RTTIME, &lim) != 0) {
      warnings.push_back(std::string("RLIMIT_RTTIME not set: ") + std::strerror(errno));
    }
    sched_param sp{};
    sp.sched_priority = cfg.sched_fifo_priority;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
    if (rc != 0) warnings.push_back(std::string("SCHED_FIFO refused: ") + std::strerror(rc));
  }
  return warnings;
}

}  // namespace satyrr
