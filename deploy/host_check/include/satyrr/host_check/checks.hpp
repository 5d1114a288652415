#pragma once
// Pure judgements of the host check: facts read from /proc, /sys and the probes come in as
// plain values (std::nullopt: the file or command was not there), a CheckResult comes out.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "satyrr/host_check/check_result.hpp"
#include "satyrr/host_check/clock_sync.hpp"
#include "satyrr/host_check/jitter_stats.hpp"
#include "satyrr/host_check/thresholds.hpp"

namespace satyrr::host_check {

enum class PreemptModel { kRt, kFull, kVoluntary, kNone, kDynamicUnknown, kUnknown };

struct KernelFacts {
  std::optional<std::string> realtime_flag;  // /sys/kernel/realtime ("1" on PREEMPT_RT)
  std::optional<std::string> version;        // /proc/sys/kernel/version (= uname -v)
  std::optional<std::string>
      dynamic_preempt;  // /sys/kernel/debug/sched/preempt, "none voluntary (full)"
};

PreemptModel preempt_model(const KernelFacts& k);
CheckResult check_preemption(const KernelFacts& k, const Thresholds& t);
// /proc/sys/kernel/sched_rt_runtime_us and sched_rt_period_us.
CheckResult check_rt_throttling(const std::optional<std::string>& runtime_us,
                                const std::optional<std::string>& period_us);
// /sys/devices/system/cpu/isolated and nohz_full (cpu lists, "" when none).
CheckResult check_isolated_cpus(const std::optional<std::string>& isolated,
                                const std::optional<std::string>& nohz_full, const Thresholds& t);
// scaling_governor of every CPU that has one ("cpu0" -> "performance"); empty: no cpufreq.
struct CpuGovernor {
  std::string cpu;
  std::string governor;
};
CheckResult check_governors(const std::vector<CpuGovernor>& governors);

// Outcome of trying a privileged call: 0 allowed, else the errno it failed with.
struct Probe {
  int error = 0;
  std::string limit;  // the relevant resource limit, for the report (e.g. "RLIMIT_RTPRIO 0")
};
CheckResult check_sched_fifo(const std::optional<Probe>& probe, int priority);
CheckResult check_mlockall(const std::optional<Probe>& probe);
// nullopt: not measured.
CheckResult check_jitter(const std::optional<JitterStats>& stats, const std::string& how,
                         const Thresholds& t);
// nullopt: no synchronisation source answered; `tried` names what was asked.
CheckResult check_clock_sync(const std::optional<ClockSync>& sync, const std::string& tried,
                             const Thresholds& t);

}  // namespace satyrr::host_check
