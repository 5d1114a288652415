#include "host_probes.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace satyrr::host_check {
namespace {
std::string limit_text(const char* name, int resource) {
  rlimit lim{};
  if (getrlimit(resource, &lim) != 0) return "";
  auto text = [](rlim_t v) {
    return v == RLIM_INFINITY ? std::string("unlimited") : std::to_string(v);
  };
  const char* root = geteuid() == 0 ? ", root: the limit does not bind" : "";
  return std::string(name) + " " + text(lim.rlim_cur) + "/" + text(lim.rlim_max) + root;
}

std::int64_t mono_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

timespec to_timespec(std::int64_t ns) {
  return timespec{static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
}
}  // namespace

std::optional<std::string> HostReader::read(const std::string& path) const {
  std::ifstream in(root_ + path);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return s.str();
}

std::vector<CpuGovernor> HostReader::governors() const {
  std::vector<std::pair<int, CpuGovernor>> found;
  std::error_code ec;
  const std::filesystem::path cpus(root_ + "/sys/devices/system/cpu");
  for (const auto& entry : std::filesystem::directory_iterator(cpus, ec)) {
    const std::string cpu = entry.path().filename().string();
    if (cpu.size() < 4 || cpu.rfind("cpu", 0) != 0 ||
        !std::all_of(cpu.begin() + 3, cpu.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      continue;
    }
    std::ifstream in(entry.path() / "cpufreq" / "scaling_governor");
    std::string governor;
    if (in >> governor) found.push_back({std::stoi(cpu.substr(3)), {cpu, governor}});
  }
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<CpuGovernor> out;
  for (auto& f : found) out.push_back(std::move(f.second));
  return out;
}

Probe probe_sched_fifo(int priority) {
  Probe p;
  p.limit = limit_text("RLIMIT_RTPRIO", RLIMIT_RTPRIO);
  std::thread t([&] {
    sched_param sp{};
    sp.sched_priority = priority;
    p.error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
  });
  t.join();
  return p;
}

Probe probe_mlockall() {
  Probe p;
  p.limit = limit_text("RLIMIT_MEMLOCK", RLIMIT_MEMLOCK);
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    p.error = errno;
  } else {
    munlockall();
  }
  return p;
}

JitterStats measure_jitter(double duration_s, double rate_hz, int priority, int cpu) {
  const auto period_ns = static_cast<std::int64_t>(1e9 / rate_hz);
  const auto count = static_cast<std::size_t>(duration_s * rate_hz);
  std::vector<std::int64_t> lateness;
  lateness.reserve(count);
  bool fifo = false;
  const bool locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
  std::thread t([&] {
    prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
    if (cpu >= 0) {
      cpu_set_t set;
      CPU_ZERO(&set);
      CPU_SET(static_cast<std::size_t>(cpu), &set);
      pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
    }
    if (priority > 0) {
      sched_param sp{};
      sp.sched_priority = priority;
      fifo = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) == 0;
    }
    constexpr std::size_t kWarmup = 10;
    std::int64_t deadline = mono_ns() + period_ns;
    for (std::size_t i = 0; i < count + kWarmup; ++i) {
      const timespec ts = to_timespec(deadline);
      while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
      }
      if (i >= kWarmup) lateness.push_back(mono_ns() - deadline);
      deadline += period_ns;
    }
  });
  t.join();
  if (locked) munlockall();
  JitterStats s = jitter_stats(lateness);
  s.period_us = static_cast<double>(period_ns) / 1000.0;
  s.duration_s = duration_s;
  s.sched_fifo = fifo;
  return s;
}

std::optional<std::string> run_command(const std::string& command, int timeout_s) {
  const std::string line = "timeout " + std::to_string(timeout_s) + " " + command + " 2>&1";
  FILE* pipe = popen(line.c_str(), "r");
  if (pipe == nullptr) return std::nullopt;
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof(buf), pipe) != nullptr) out += buf;
  const int status = pclose(pipe);
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
  return out;
}

}  // namespace satyrr::host_check
