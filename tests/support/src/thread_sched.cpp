#include "satyrr/testing/thread_sched.hpp"

#include <sched.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace satyrr::testing {
namespace {

std::set<int> cpus_of(pid_t tid, bool& ok) {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::set<int> cpus;
  if (sched_getaffinity(tid, sizeof set, &set) != 0) {
    ok = false;
    return cpus;
  }
  for (int c = 0; c < CPU_SETSIZE; ++c) {
    if (CPU_ISSET(c, &set)) cpus.insert(c);
  }
  return cpus;
}

}  // namespace

std::vector<ThreadSched> read_thread_sched(pid_t pid) {
  const std::filesystem::path task = "/proc/" + std::to_string(pid) + "/task";
  std::error_code ec;
  std::filesystem::directory_iterator it(task, ec);
  if (ec) throw std::runtime_error("cannot list " + task.string() + ": " + ec.message());
  std::vector<ThreadSched> out;
  for (const auto& entry : it) {
    ThreadSched t;
    t.tid = static_cast<pid_t>(std::stol(entry.path().filename().string()));
    std::ifstream comm(entry.path() / "comm");
    std::getline(comm, t.name);
    t.read_ok = static_cast<bool>(comm);
    t.policy = sched_getscheduler(t.tid);
    sched_param sp{};
    if (t.policy < 0 || sched_getparam(t.tid, &sp) != 0) t.read_ok = false;
    t.priority = sp.sched_priority;
    t.cpus = cpus_of(t.tid, t.read_ok);
    out.push_back(t);
  }
  return out;
}

std::set<int> own_cpus() {
  bool ok = true;
  return cpus_of(0, ok);
}

std::string policy_name(int policy) {
  switch (policy) {
    case SCHED_OTHER:
      return "OTHER";
    case SCHED_FIFO:
      return "FIFO";
    case SCHED_RR:
      return "RR";
    case SCHED_BATCH:
      return "BATCH";
    case SCHED_IDLE:
      return "IDLE";
    default:
      return "policy " + std::to_string(policy);
  }
}

std::string describe(const ThreadSched& t) {
  std::ostringstream os;
  os << t.tid << " '" << t.name << "' " << policy_name(t.policy) << " " << t.priority << " cpus {";
  bool first = true;
  for (int c : t.cpus) {
    os << (first ? "" : ",") << c;
    first = false;
  }
  os << "}";
  return os.str();
}

}  // namespace satyrr::testing
