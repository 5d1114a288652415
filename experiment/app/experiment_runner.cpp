#include "experiment_runner.hpp"

#include <time.h>

#include <atomic>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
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

RunnerResult run_all(const std::vector<Combination>& combos, const RunnerOptions& o, std::FILE* progress) {
  const int max_attempts = o.max_attempts > 0 ? o.max_attempts : 2 * o.successes + 5;
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::vector<RunResult>> per(combos.size());
  std::vector<double> sim_s(combos.size(), 0.0);
  std::atomic<std::size_t> next{0};
  std::atomic<int> done_runs{0};
  std::mutex print_mutex;
  const double t0 = wall_now_s();
  if (!o.out_dir.empty()) std::filesystem::create_directories(std::filesystem::path(o.out_dir) / "runs");

  auto work = [&]() {
    for (std::size_t c = next++; c < combos.size(); c = next++) {
      int ok = 0;
      bool bag_written = false;
      for (int attempt = 0; attempt < max_attempts && ok < o.successes; ++attempt) {
        RunSpec spec = combos[c].spec;
        spec.seed = o.base_seed + 1000 * c + static_cast<std::uint64_t>(attempt);
        spec.run = attempt + 1;
        spec.keep_trace = o.traces && !o.out_dir.empty();
        RunOutput out = run_course(spec);
        sim_s[c] += out.simulated_s;
        if (out.result.success) ++ok;
        if (spec.keep_trace) {
          const std::filesystem::path base = std::filesystem::path(o.out_dir) / "runs" / run_name(out.result);
          std::vector<TraceRow> rows;
          for (std::size_t i = 0; i < out.trace.size(); i += static_cast<std::size_t>(o.trace_decimation)) rows.push_back(out.trace[i]);
          std::ofstream(base.string() + ".csv") << trace_csv(rows);
          const bool want_bag = o.bags == "all" || (o.bags == "first" && out.result.success && !bag_written);
          if (want_bag) {
            std::filesystem::remove_all(base.string() + ".bag");
            const std::string err = write_trace_bag(out, base.string() + ".bag");
            if (err.empty()) {
              bag_written = true;
              out.result.trace_file = base.filename().string() + ".bag";
            }
          }
        }
        per[c].push_back(out.result);
        const int n = ++done_runs;
        if (progress != nullptr) {
          const std::lock_guard<std::mutex> lock(print_mutex);
          const RunResult& r = out.result;
          std::fprintf(progress, "\r[%3d runs, %5.1f s] %-32s run %2d: %-20s CT %5.2f s   ", n, wall_now_s() - t0,
                       r.combination.c_str(), r.run, r.success ? "ok" : to_string(r.failure), r.completion_time_s);
          std::fflush(progress);
        }
      }
    }
  };
  std::exception_ptr error;
  auto worker = [&]() {
    try {
      work();
    } catch (...) {
      const std::lock_guard<std::mutex> lock(print_mutex);
      if (!error) error = std::current_exception();
      next = combos.size();  // the others stop after their current combination
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::min<int>(jobs, static_cast<int>(combos.size())); ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  if (progress != nullptr) std::fprintf(progress, "\n");
  RunnerResult r;
  for (std::size_t c = 0; c < combos.size(); ++c) {
    r.runs.insert(r.runs.end(), per[c].begin(), per[c].end());
    r.simulated_s += sim_s[c];
  }
  r.wall_s = wall_now_s() - t0;
  return r;
}

}  // namespace satyrr::experiment
