#pragma once
// Runs combinations over the machine's cores: each combination until `successes` runs
// succeeded (the paper's "10 successful runs", failures counted on the way) or
// max_attempts runs were made. Runs go in rounds (each combination as many new attempts
// as it lacks successes), a round's runs spread over `jobs` threads; each run is
// single-threaded and deterministic (seed = base_seed + 1000 x combination + attempt), so
// the results do not depend on the number of jobs. A progress line goes to `progress`.
#include <cstdio>
#include <string>
#include <vector>

#include "presets.hpp"

namespace satyrr::experiment {

struct RunnerOptions {
  int successes = 10;
  int max_attempts = 0;  // 0: 2 x successes + 5
  int jobs = 0;          // 0: hardware concurrency
  std::uint64_t base_seed = 1;
  std::string out_dir;         // empty: no files
  std::string bags = "first";  // first (the first successful run of each combination) | all | none
  int trace_decimation = 8;    // trace CSV: every n-th robot step (833 Hz / 8 = 104 Hz)
  bool traces = true;
};

struct RunnerResult {
  std::vector<RunResult> runs;  // combination order, then attempt order
  double wall_s = 0.0;
  double simulated_s = 0.0;  // total harness time over all runs
};

RunnerResult run_all(const std::vector<Combination>& combos, const RunnerOptions& o,
                     std::FILE* progress);

}  // namespace satyrr::experiment
