#pragma once
// I/O edge of the host check: reads /proc and /sys below a root folder (a fake tree in
// tests), tries SCHED_FIFO and mlockall, measures timer jitter, runs the clock daemons' CLIs.
#include <optional>
#include <string>
#include <vector>

#include "satyrr/host_check/checks.hpp"

namespace satyrr::host_check {

class HostReader {
 public:
  explicit HostReader(std::string root) : root_(std::move(root)) {}
  // Contents of `path` (absolute, e.g. "/proc/sys/kernel/version") below the root.
  std::optional<std::string> read(const std::string& path) const;
  // Every /sys/devices/system/cpu/cpuN/cpufreq/scaling_governor, by CPU number.
  std::vector<CpuGovernor> governors() const;

 private:
  std::string root_;
};

// Tries SCHED_FIFO at `priority` on a scratch thread (the caller keeps its policy).
Probe probe_sched_fifo(int priority);
// Tries mlockall(MCL_CURRENT | MCL_FUTURE), then undoes it.
Probe probe_mlockall();
// Sleeps on absolute CLOCK_MONOTONIC deadlines at rate_hz for duration_s on a scratch thread
// (SCHED_FIFO at `priority` when allowed, on `cpu` when >= 0, timer slack 1 ns, memory
// locked) and returns the wake-up lateness statistics.
JitterStats measure_jitter(double duration_s, double rate_hz, int priority, int cpu);
// stdout+stderr of a shell command with a timeout; nullopt when it could not run or exited
// non-zero.
std::optional<std::string> run_command(const std::string& command, int timeout_s);

}  // namespace satyrr::host_check
