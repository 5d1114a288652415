// satyrr_host_check: is this computer ready for the real-time loop? Prints one PASS / WARN /
// FAIL line per check and exits 0 when ready (no FAIL), 1 when not, 2 on a bad command line.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>
#include <vector>

#include "host_probes.hpp"

namespace {
using namespace satyrr::host_check;

struct Options {
  std::string root;  // "" = the real /proc and /sys
  double duration_s = 2.0;
  double rate_hz = 1000.0;
  int priority = 80;
  int cpu = -1;
  bool no_probes = false;
  std::string clock = "auto";
  std::string chrony_file;
  std::string pmc_file;
  Thresholds t;
};

CheckResult clock_check(const Options& o) {
  const HostReader files("");
  std::string tried;
  auto source = [&](const std::string& file, const std::string& command) {
    tried += (tried.empty() ? "" : ", ") + (file.empty() ? command : file);
    return file.empty() ? run_command(command, 3) : files.read(file);
  };
  std::optional<ClockSync> sync;
  if (o.clock == "none") return {"clock sync", Level::kSkip, "not checked (--clock none)"};
  if (o.clock == "auto" || o.clock == "chrony") {
    if (!(o.clock == "auto" && !o.pmc_file.empty() && o.chrony_file.empty())) {
      if (auto text = source(o.chrony_file, "chronyc -n tracking"))
        sync = parse_chrony_tracking(*text);
    }
  }
  if (!sync && (o.clock == "auto" || o.clock == "ptp")) {
    if (!(o.clock == "auto" && !o.chrony_file.empty() && o.pmc_file.empty())) {
      if (auto text = source(o.pmc_file, "pmc -u -b 0 'GET TIME_STATUS_NP'"))
        sync = parse_pmc_time_status(*text);
    }
  }
  return check_clock_sync(sync, tried, o.t);
}

std::vector<CheckResult> run_checks(const Options& o) {
  const HostReader host(o.root);
  std::vector<CheckResult> results;
  KernelFacts k{host.read("/sys/kernel/realtime"), host.read("/proc/sys/kernel/version"),
                host.read("/sys/kernel/debug/sched/preempt")};
  results.push_back(check_preemption(k, o.t));
  results.push_back(check_rt_throttling(host.read("/proc/sys/kernel/sched_rt_runtime_us"),
                                        host.read("/proc/sys/kernel/sched_rt_period_us")));
  results.push_back(check_isolated_cpus(host.read("/sys/devices/system/cpu/isolated"),
                                        host.read("/sys/devices/system/cpu/nohz_full"), o.t));
  results.push_back(check_governors(host.governors()));
  if (o.no_probes) {
    results.push_back(check_sched_fifo(std::nullopt, o.priority));
    results.push_back(check_mlockall(std::nullopt));
    results.push_back(check_jitter(std::nullopt, "--no-probes", o.t));
  } else {
    results.push_back(check_sched_fifo(probe_sched_fifo(o.priority), o.priority));
    results.push_back(check_mlockall(probe_mlockall()));
    if (o.duration_s > 0.0) {
      std::printf("measuring timer jitter for %.1f s at %.0f Hz ...\n", o.duration_s, o.rate_hz);
      std::fflush(stdout);
      const std::string how = o.cpu >= 0 ? "cpu " + std::to_string(o.cpu) : "";
      results.push_back(
          check_jitter(measure_jitter(o.duration_s, o.rate_hz, o.priority, o.cpu), how, o.t));
    } else {
      results.push_back(check_jitter(std::nullopt, "--duration 0", o.t));
    }
  }
  results.push_back(clock_check(o));
  return results;
}
}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "satyrr_host_check: is this computer ready for SATYRR's real-time loop?\n"
      "Exit status: 0 ready (no FAIL), 1 not ready, 2 bad command line."};
  app.add_option("--root", o.root, "read /proc and /sys below this folder (a fake machine)");
  app.add_option("--duration", o.duration_s, "timer jitter measurement, s (0: skip)")
      ->check(CLI::Range(0.0, 600.0));
  app.add_option("--rate-hz", o.rate_hz, "timer jitter loop rate")
      ->check(CLI::Range(10.0, 20000.0));
  app.add_option("--priority", o.priority, "SCHED_FIFO priority to try and to measure at")
      ->check(CLI::Range(1, 99));
  app.add_option("--cpu", o.cpu, "pin the jitter loop to this CPU (the loop's isolated CPU)")
      ->check(CLI::Range(0, 1023));
  app.add_flag("--no-probes", o.no_probes, "skip SCHED_FIFO, mlockall and jitter (fake machines)");
  app.add_option("--clock", o.clock, "clock sync source")
      ->check(CLI::IsMember({"auto", "chrony", "ptp", "none"}));
  app.add_option("--chrony-tracking-file", o.chrony_file,
                 "read `chronyc -n tracking` output from a file");
  app.add_option("--pmc-file", o.pmc_file,
                 "read `pmc -u -b 0 'GET TIME_STATUS_NP'` output from a file");
  app.add_option("--jitter-p99-warn-us", o.t.jitter_p99_warn_us)->capture_default_str();
  app.add_option("--jitter-p99-fail-us", o.t.jitter_p99_fail_us)->capture_default_str();
  app.add_option("--jitter-max-warn-us", o.t.jitter_max_warn_us)->capture_default_str();
  app.add_option("--jitter-max-fail-us", o.t.jitter_max_fail_us)->capture_default_str();
  app.add_option("--clock-offset-warn-us", o.t.clock_offset_warn_us)->capture_default_str();
  app.add_option("--clock-offset-fail-us", o.t.clock_offset_fail_us)->capture_default_str();
  app.add_flag("--require-preempt-rt", o.t.require_preempt_rt,
               "a kernel without PREEMPT_RT is FAIL");
  app.add_flag("--require-isolated-cpus", o.t.require_isolated_cpus, "no isolated CPU is FAIL");
  bool clock_optional = false;
  app.add_flag("--clock-sync-optional", clock_optional,
               "no synchronised clock is WARN, not FAIL (one computer)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  o.t.require_clock_sync = !clock_optional;
  const auto results = run_checks(o);
  std::printf("satyrr_host_check: %s\n%s",
              o.root.empty() ? "this computer" : ("machine under " + o.root).c_str(),
              format_report(results).c_str());
  return host_ready(results) ? 0 : 1;
}
