// The experiment harness's speed (issue 18: >= 100x real time per core for the whole chain;
// experiment 1, 80 runs, in < 30 s on two cores). Prints figures, asserts nothing.
//   experiment_bench [runs_per_combination] [jobs]     (default 10, 2)
// (1) one run of the 3-cone course with the HMI (the whole chain, one thread, no trace):
//     simulated seconds / wall seconds; (2) paper-exp1 until N successes per combination,
//     no traces, on `jobs` threads: wall time, runs, x real time over all threads.
#include <time.h>

#include <cstdio>
#include <cstdlib>

#include "experiment_runner.hpp"
#include "satyrr/experiment/experiment_config_yaml.hpp"

namespace se = satyrr::experiment;

namespace {
double clock_s(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
double now_s() { return clock_s(CLOCK_MONOTONIC); }
}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::atoi(argv[1]) : 10;
  const int jobs = argc > 2 ? std::atoi(argv[2]) : 2;
  const se::HarnessConfig h =
      se::load_harness_config(SATYRR_EXPERIMENTS_DEFAULT_DIR "/harness.yaml");
  for (const char* course : {"straight", "cone"}) {
    se::RunSpec s = se::single_combination({course, "hmi", "velocity", "a", 1.0}, h).spec;
    s.keep_trace = false;
    const double t0 = now_s();
    const double c0 = clock_s(CLOCK_THREAD_CPUTIME_ID);
    const se::RunOutput out = se::run_course(s);
    const double wall = now_s() - t0;
    const double cpu = clock_s(CLOCK_THREAD_CPUTIME_ID) - c0;
    std::printf(
        "one run, %s course, whole chain, 1 thread: %.2f s simulated (%s, CT %.2f s) in %.3f s "
        "wall = %.0fx real "
        "time; %.3f s CPU = %.0fx real time per core\n",
        course, out.simulated_s, out.result.success ? "ok" : se::to_string(out.result.failure),
        out.result.completion_time_s, wall, out.simulated_s / wall, cpu, out.simulated_s / cpu);
  }
  se::RunnerOptions o;
  o.successes = runs;
  o.jobs = jobs;
  o.traces = false;
  const double c0 = clock_s(CLOCK_PROCESS_CPUTIME_ID);
  const se::RunnerResult r = se::run_all(se::preset_combinations("paper-exp1", h), o, nullptr);
  const double cpu = clock_s(CLOCK_PROCESS_CPUTIME_ID) - c0;
  std::printf(
      "paper-exp1, %d successes per combination: %zu runs, %.0f s simulated in %.2f s wall on %d "
      "threads "
      "(%.0fx real time in total, %.0fx per thread); %.2f s CPU = %.0fx real time per core\n",
      runs, r.runs.size(), r.simulated_s, r.wall_s, jobs, r.simulated_s / r.wall_s,
      r.simulated_s / r.wall_s / jobs, cpu, r.simulated_s / cpu);
  std::printf("(wall figures share the machine with whatever else runs: see the load average)\n");
  return 0;
}
