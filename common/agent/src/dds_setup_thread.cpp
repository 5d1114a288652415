#include "satyrr/agent/dds_setup_thread.hpp"

#include <pthread.h>

#include <algorithm>
#include <exception>
#include <thread>

#include "satyrr/common/realtime.hpp"
#include "satyrr/dds/log_thread.hpp"

namespace satyrr::agent {

std::vector<std::string> create_dds_entities(const RealtimeConfig& rt,
                                             const std::function<void()>& make) {
  std::vector<std::string> warnings;
  std::exception_ptr error;
  const bool fifo = rt.dds_sched_fifo_priority > 0;
  std::thread setup([&] {
    pthread_setname_np(pthread_self(), kDdsThreadName);
    warnings = apply_dds_realtime(rt);
    if (fifo) set_rttime_limit(std::max(rt.rttime_limit_s, kSetupRttimeLimitS), warnings);
    try {
      make();
      dds::start_log_thread();
    } catch (...) {
      error = std::current_exception();
    }
  });
  setup.join();
  if (fifo) set_rttime_limit(rt.rttime_limit_s, warnings);  // the set-up thread is gone
  if (error) std::rethrow_exception(error);
  return warnings;
}

}  // namespace satyrr::agent
