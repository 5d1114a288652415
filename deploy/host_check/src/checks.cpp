#include "satyrr/host_check/checks.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace satyrr::host_check {
namespace {
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}
std::string fmt(const char* format, double a, double b = 0.0, double c = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), format, a, b, c);
  return buf;
}
bool contains(const std::string& s, const char* word) { return s.find(word) != std::string::npos; }
}  // namespace

PreemptModel preempt_model(const KernelFacts& k) {
  if (k.realtime_flag && trim(*k.realtime_flag) == "1") return PreemptModel::kRt;
  const std::string v = k.version.value_or("");
  if (contains(v, "PREEMPT_RT")) return PreemptModel::kRt;
  if (contains(v, "PREEMPT_DYNAMIC")) {
    // The active mode is the parenthesised one: "none voluntary (full)".
    const std::string d = k.dynamic_preempt.value_or("");
    if (contains(d, "(full)")) return PreemptModel::kFull;
    if (contains(d, "(voluntary)")) return PreemptModel::kVoluntary;
    if (contains(d, "(none)")) return PreemptModel::kNone;
    return PreemptModel::kDynamicUnknown;
  }
  if (contains(v, "PREEMPT")) return PreemptModel::kFull;
  if (k.version) return PreemptModel::kVoluntary;  // no PREEMPT flag: voluntary or none
  return PreemptModel::kUnknown;
}

CheckResult check_preemption(const KernelFacts& k, const Thresholds& t) {
  CheckResult r{"kernel preemption", Level::kWarn, ""};
  const std::string v = "(uname -v: " + trim(k.version.value_or("?")) + ")";
  const Level not_rt = t.require_preempt_rt ? Level::kFail : Level::kWarn;
  switch (preempt_model(k)) {
    case PreemptModel::kRt:
      return {r.name, Level::kPass, "PREEMPT_RT " + v};
    case PreemptModel::kFull:
      return {r.name, not_rt,
              "PREEMPT (full) but not PREEMPT_RT " + v + ": install linux-image-rt-amd64"};
    case PreemptModel::kDynamicUnknown:
      return {r.name, not_rt,
              "PREEMPT_DYNAMIC, active mode unknown (boot with preempt=full at least) " + v +
                  ": install linux-image-rt-amd64"};
    case PreemptModel::kVoluntary:
    case PreemptModel::kNone:
      return {
          r.name, Level::kFail,
          "no kernel preemption " + v + ": millisecond latencies; install linux-image-rt-amd64"};
    case PreemptModel::kUnknown:
      break;
  }
  return {r.name, Level::kFail, "kernel version unreadable (/proc/sys/kernel/version)"};
}

CheckResult check_rt_throttling(const std::optional<std::string>& runtime_us,
                                const std::optional<std::string>& period_us) {
  const std::string name = "rt throttling";
  if (!runtime_us) return {name, Level::kWarn, "/proc/sys/kernel/sched_rt_runtime_us unreadable"};
  const std::string rt = trim(*runtime_us);
  if (rt == "-1") return {name, Level::kPass, "off (sched_rt_runtime_us = -1)"};
  return {name, Level::kWarn,
          "on: SCHED_FIFO threads get " + rt + " of every " + trim(period_us.value_or("?")) +
              " us; a busy real-time loop is stalled at the limit (sysctl "
              "kernel.sched_rt_runtime_us=-1)"};
}

CheckResult check_isolated_cpus(const std::optional<std::string>& isolated,
                                const std::optional<std::string>& nohz_full, const Thresholds& t) {
  const std::string name = "isolated cpus";
  const std::string iso = trim(isolated.value_or(""));
  const std::string nohz = trim(nohz_full.value_or(""));
  if (!iso.empty()) {
    return {name, Level::kPass,
            iso + (nohz.empty() ? " (no nohz_full)" : ", nohz_full " + nohz) +
                ": put the loop there (realtime.cpu_affinity)"};
  }
  return {name, t.require_isolated_cpus ? Level::kFail : Level::kWarn,
          "none: add isolcpus=, nohz_full=, rcu_nocbs= to the kernel command line"};
}

CheckResult check_governors(const std::vector<CpuGovernor>& governors) {
  const std::string name = "cpu governor";
  if (governors.empty())
    return {name, Level::kPass, "no cpufreq scaling (fixed frequency or a VM)"};
  std::string others;
  for (const auto& g : governors) {
    if (trim(g.governor) != "performance") others += " " + g.cpu + ":" + trim(g.governor);
  }
  if (others.empty())
    return {name, Level::kPass, "performance on all " + std::to_string(governors.size()) + " cpus"};
  return {name, Level::kWarn,
          "not performance:" + others + " (cpupower frequency-set -g performance)"};
}

CheckResult check_sched_fifo(const std::optional<Probe>& probe, int priority) {
  const std::string name = "sched_fifo";
  if (!probe) return {name, Level::kSkip, "not tried"};
  const std::string limit = probe->limit.empty() ? "" : " (" + probe->limit + ")";
  if (probe->error == 0)
    return {name, Level::kPass, "priority " + std::to_string(priority) + " allowed" + limit};
  return {name, Level::kFail,
          "priority " + std::to_string(priority) + " refused: " + std::strerror(probe->error) +
              limit + "; the systemd units set LimitRTPRIO=99"};
}

CheckResult check_mlockall(const std::optional<Probe>& probe) {
  const std::string name = "mlockall";
  if (!probe) return {name, Level::kSkip, "not tried"};
  const std::string limit = probe->limit.empty() ? "" : " (" + probe->limit + ")";
  if (probe->error == 0) return {name, Level::kPass, "MCL_CURRENT|MCL_FUTURE allowed" + limit};
  return {name, Level::kFail,
          std::string("refused: ") + std::strerror(probe->error) + limit +
              "; the systemd units set LimitMEMLOCK=infinity"};
}

CheckResult check_jitter(const std::optional<JitterStats>& s, const std::string& how,
                         const Thresholds& t) {
  const std::string name = "timer jitter";
  if (!s || s->samples == 0)
    return {name, Level::kSkip, "not measured" + (how.empty() ? "" : " (" + how + ")")};
  std::string d = fmt("p50 %.1f us, p99 %.1f us, max %.1f us", s->p50_us, s->p99_us, s->max_us);
  d += fmt(" over %.0f wake-ups at %.0f Hz", static_cast<double>(s->samples), 1e6 / s->period_us);
  d += s->sched_fifo ? " (SCHED_FIFO" : " (SCHED_OTHER: SCHED_FIFO was refused";
  d += how.empty() ? ")" : ", " + how + ")";
  Level level = Level::kPass;
  if (s->p99_us > t.jitter_p99_warn_us || s->max_us > t.jitter_max_warn_us) level = Level::kWarn;
  if (s->p99_us > t.jitter_p99_fail_us || s->max_us > t.jitter_max_fail_us) level = Level::kFail;
  if (level != Level::kPass) {
    d += fmt("; limits p99 %.0f/%.0f us, max %.0f", t.jitter_p99_warn_us, t.jitter_p99_fail_us,
             t.jitter_max_warn_us);
    d += fmt("/%.0f us (warn/fail)", t.jitter_max_fail_us);
  }
  return {name, level, d};
}

CheckResult check_clock_sync(const std::optional<ClockSync>& sync, const std::string& tried,
                             const Thresholds& t) {
  const std::string name = "clock sync";
  if (!sync) {
    return {name, t.require_clock_sync ? Level::kFail : Level::kWarn,
            "no synchronisation source answered (" + tried +
                "): one-way latency between the two computers needs chrony or linuxptp"};
  }
  const std::string d = sync->source + fmt(": offset %+.1f us, ", sync->offset_us) + sync->detail;
  if (!sync->synchronised)
    return {name, t.require_clock_sync ? Level::kFail : Level::kWarn, "not synchronised, " + d};
  const double off = std::fabs(sync->offset_us);
  if (off > t.clock_offset_fail_us)
    return {name, Level::kFail, d + fmt(" (limit %.0f us)", t.clock_offset_fail_us)};
  if (off > t.clock_offset_warn_us)
    return {name, Level::kWarn, d + fmt(" (warn above %.0f us)", t.clock_offset_warn_us)};
  return {name, Level::kPass, d};
}

}  // namespace satyrr::host_check
