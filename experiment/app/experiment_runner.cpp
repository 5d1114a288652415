#include "experiment_runner.hpp"

#include <time.h>

#include <atomic>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <thread>

namespace satyrr::experiment {
namespace {

// The runner's own wall clock (progress and the benchmark figure; never in a run).
double wall_now_s() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::string run_name(const RunResult& r) { return r.combination + "-run" + std::to_string(r.run); }

}  // namespace

RunnerResult run_all(const std::vector<Combination>& combos, const RunnerOptions& o,
                     std::FILE* progress) {
  const int max_attempts = o.max_attempts > 0 ? o.max_attempts : 2 * o.successes + 5;
  const int jobs =
      o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const bool files = !o.out_dir.empty();
  if (files) std::filesystem::create_directories(std::filesystem::path(o.out_dir) / "runs");
  std::vector<std::vector<std::optional<RunResult>>> per(
      combos.size(), std::vector<std::optional<RunResult>>(max_attempts));
  std::vector<double> sim_s(combos.size(), 0.0);
  std::vector<int> attempts(combos.size(), 0);
  std::mutex mutex;  // progress line, sim_s, the first error
  std::exception_ptr error;
  int done_runs = 0;
  const double t0 = wall_now_s();

  auto spec_of = [&](std::size_t c, int attempt) {
    RunSpec spec = combos[c].spec;
    spec.seed = o.base_seed + 1000 * c + static_cast<std::uint64_t>(attempt);
    spec.run = attempt + 1;
    return spec;
  };
  auto run_one = [&](std::size_t c, int attempt) {
    RunSpec spec = spec_of(c, attempt);
    spec.keep_trace = o.traces && files;
    RunOutput out = run_course(spec);
    if (spec.keep_trace) {
      const std::filesystem::path base =
          std::filesystem::path(o.out_dir) / "runs" / run_name(out.result);
      std::vector<TraceRow> rows;
      for (std::size_t i = 0; i < out.trace.size();
           i += static_cast<std::size_t>(o.trace_decimation))
        rows.push_back(out.trace[i]);
      std::ofstream(base.string() + ".csv") << trace_csv(rows);
      if (o.bags == "all") {
        std::filesystem::remove_all(base.string() + ".bag");
        if (write_trace_bag(out, base.string() + ".bag").empty())
          out.result.trace_file = base.filename().string() + ".bag";
      }
    }
    const std::lock_guard<std::mutex> lock(mutex);
    sim_s[c] += out.simulated_s;
    per[c][static_cast<std::size_t>(attempt)] = out.result;
    ++done_runs;
    if (progress != nullptr) {
      const RunResult& r = out.result;
      std::fprintf(progress, "\r[%3d runs, %5.1f s] %-32s run %2d: %-20s CT %5.2f s   ", done_runs,
                   wall_now_s() - t0, r.combination.c_str(), r.run,
                   r.success ? "ok" : to_string(r.failure), r.completion_time_s);
      std::fflush(progress);
    }
  };
  auto successes = [&](std::size_t c) {
    int n = 0;
    for (const auto& r : per[c]) n += r && r->success ? 1 : 0;
    return n;
  };
  // Rounds: each combination gets as many new attempts as it lacks successes (so it never
  // gets more than it needs), all of a round's runs spread over the threads. Which runs are
  // made depends only on earlier rounds' results: the same for any number of threads.
  while (true) {
    std::vector<std::pair<std::size_t, int>> tasks;
    for (std::size_t c = 0; c < combos.size(); ++c) {
      const int need = std::min(o.successes - successes(c), max_attempts - attempts[c]);
      for (int k = 0; k < need; ++k) tasks.emplace_back(c, attempts[c]++);
    }
    if (tasks.empty()) break;
    std::atomic<std::size_t> next{0};
    auto worker = [&]() {
      try {
        for (std::size_t t = next++; t < tasks.size(); t = next++)
          run_one(tasks[t].first, tasks[t].second);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        next = tasks.size();
      }
    };
    std::vector<std::thread> threads;
    for (int j = 0; j < std::min<int>(jobs, static_cast<int>(tasks.size())); ++j)
      threads.emplace_back(worker);
    for (auto& t : threads) t.join();
    if (error) std::rethrow_exception(error);
  }
  if (progress != nullptr) std::fprintf(progress, "\n");
  RunnerResult r;
  for (std::size_t c = 0; c < combos.size(); ++c) {
    // bags "first": the first successful run of each combination, simulated again from its
    // seed (deterministic: the same run) with its wire messages kept.
    if (files && o.traces && o.bags == "first") {
      for (auto& res : per[c]) {
        if (!res || !res->success) continue;
        RunSpec spec = spec_of(c, res->run - 1);
        spec.keep_trace = true;
        const RunOutput out = run_course(spec);
        const std::filesystem::path bag =
            std::filesystem::path(o.out_dir) / "runs" / (run_name(*res) + ".bag");
        std::filesystem::remove_all(bag);
        if (write_trace_bag(out, bag.string()).empty()) res->trace_file = bag.filename().string();
        break;
      }
    }
    for (const auto& res : per[c]) {
      if (res) r.runs.push_back(*res);
    }
    r.simulated_s += sim_s[c];
  }
  r.wall_s = wall_now_s() - t0;
  return r;
}

}  // namespace satyrr::experiment
