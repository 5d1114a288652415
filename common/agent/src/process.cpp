#include "satyrr/agent/process.hpp"

#include <pthread.h>
#include <sys/random.h>

#include <cerrno>
#include <csignal>
#include <ctime>
#include <random>

namespace satyrr::agent {
namespace {
sigset_t shutdown_set() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  return set;
}
}  // namespace

void block_shutdown_signals() {
  const sigset_t set = shutdown_set();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
}

int wait_for_shutdown_signal(int timeout_ms) {
  const sigset_t set = shutdown_set();
  timespec ts{timeout_ms / 1000, static_cast<long>(timeout_ms % 1000) * 1'000'000L};
  const int sig = sigtimedwait(&set, nullptr, &ts);
  return sig > 0 ? sig : 0;
}

std::uint64_t new_session_id() {
  std::uint64_t id = 0;
  while (id == 0) {
    if (getrandom(&id, sizeof(id), 0) != static_cast<ssize_t>(sizeof(id))) {
      std::random_device rd;
      id = (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
    }
  }
  return id;
}

}  // namespace satyrr::agent
