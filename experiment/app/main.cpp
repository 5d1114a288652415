// satyrr_experiment: the paper's experiments in simulation (issue 18).
//   satyrr_experiment --preset paper-exp1 --runs 10 --out DIR
//   satyrr_experiment --course cone --input joystick --mapping velocity --pilot a --runs 5 --out
//   DIR satyrr_experiment --oscillation            (standing oscillation: default vs paper profile)
// Writes DIR/report.md, DIR/results.csv, DIR/runs.csv, DIR/runs/<run>.csv (+ .bag).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <thread>

#include "experiment_runner.hpp"
#include "report.hpp"
#include "satyrr/experiment/experiment_config_yaml.hpp"

namespace se = satyrr::experiment;

namespace {
double standing_amplitude_m(const se::HarnessConfig& h, bool paper_profile) {
  se::Combination c = se::single_combination({"straight", "hmi", "velocity", "b", 1.0}, h);
  c.spec.stand_still_s = 12.0;
  c.spec.keep_trace = false;
  if (paper_profile) {
    c.spec.actuation_delay_s = h.paper_oscillation_actuation_delay_s;
    c.spec.wheel_coulomb_friction_nm = h.paper_oscillation_wheel_coulomb_nm;
  }
  return se::run_course(c.spec).standing_amplitude_m;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"SATYRR experiment harness: the paper's courses, pilots and results in simulation"};
  std::string harness_file = std::string(SATYRR_EXPERIMENTS_DEFAULT_DIR) + "/harness.yaml";
  std::string preset, out_dir;
  se::PresetOptions single;
  se::RunnerOptions ro;
  bool oscillation = false;
  bool no_traces = false;
  app.add_option("--harness", harness_file,
                 "harness configuration (deploy/experiments/harness.yaml)");
  app.add_option("--preset", preset,
                 "paper-exp1 | paper-exp2 (else one combination from the flags below)");
  app.add_option("--runs", ro.successes, "successful runs per combination")
      ->check(CLI::Range(1, 1000));
  app.add_option("--max-attempts", ro.max_attempts,
                 "runs per combination at most (0: 2 x runs + 5)");
  app.add_option("--out", out_dir, "output folder (report.md, results.csv, runs/)");
  app.add_option("--course", single.course, "straight | cone");
  app.add_option("--input", single.input, "hmi | joystick");
  app.add_option("--mapping", single.mapping, "velocity | acceleration");
  app.add_option("--pilot", single.pilot, "a | b");
  app.add_option("--gain-scale", single.gain_scale, "velocity mapping gains x this")
      ->check(CLI::Range(0.5, 2.0));
  app.add_option("--jobs", ro.jobs, "threads (0: one per core)");
  app.add_option("--seed", ro.base_seed, "base seed");
  app.add_option("--bags", ro.bags, "first | all | none: per-run bags of the wire messages")
      ->check(CLI::IsMember({"first", "all", "none"}));
  app.add_flag("--no-traces", no_traces, "no per-run trace files");
  app.add_flag("--oscillation", oscillation,
               "measure the standing oscillation (default vs paper-matching profile)");
  CLI11_PARSE(app, argc, argv);
  ro.traces = !no_traces;
  try {
    const se::HarnessConfig h = se::load_harness_config(harness_file);
    se::ReportContext ctx;
    if (oscillation) {
      ctx.oscillation_default_m = standing_amplitude_m(h, false);
      ctx.oscillation_paper_profile_m = standing_amplitude_m(h, true);
      std::printf(
          "standing oscillation (half peak-to-peak of the wheel position): default +-%.4f m, paper "
          "profile +-%.4f m "
          "(paper: +-0.075 m)\n",
          ctx.oscillation_default_m, ctx.oscillation_paper_profile_m);
      if (preset.empty() && out_dir.empty()) return 0;
    }
    const std::vector<se::Combination> combos =
        preset.empty() ? std::vector<se::Combination>{se::single_combination(single, h)}
                       : se::preset_combinations(preset, h);
    ro.out_dir = out_dir;
    const se::RunnerResult r = se::run_all(combos, ro, stderr);
    const auto summary = se::summarise(r.runs);
    std::printf("%s", se::results_markdown(summary).c_str());
    std::printf("%zu runs, %.0f s simulated in %.2f s wall (%.0fx real time over all threads)\n",
                r.runs.size(), r.simulated_s, r.wall_s, r.simulated_s / r.wall_s);
    if (!out_dir.empty()) {
      ctx.preset = preset.empty() ? combos.front().spec.combination : preset;
      std::string cmd;
      for (int i = 0; i < argc; ++i) cmd.append(i ? " " : "").append(argv[i]);
      ctx.command_line = cmd;
      ctx.successes_per_combination = ro.successes;
      ctx.wall_s = r.wall_s;
      ctx.simulated_s = r.simulated_s;
      ctx.jobs = ro.jobs > 0 ? ro.jobs
                             : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
      std::filesystem::create_directories(out_dir);
      std::ofstream(out_dir + "/results.csv") << se::results_csv(summary);
      std::ofstream(out_dir + "/runs.csv") << se::runs_csv(r.runs);
      std::ofstream courses(out_dir + "/courses.csv");
      courses << "course,finish_x_m,region_y_min_m,region_y_max_m,cone_radius_m,footprint_radius_m,"
                 "cone_x_m,cone_y_m\n";
      std::vector<std::string> seen;
      for (const auto& c : combos) {
        const se::Course& k = c.spec.course;
        if (std::find(seen.begin(), seen.end(), k.name) != seen.end()) continue;
        seen.push_back(k.name);
        const std::string head =
            k.name + "," + std::to_string(k.finish_x_m) + "," + std::to_string(k.region_y_m[0]) +
            "," + std::to_string(k.region_y_m[1]) + "," + std::to_string(k.cone_radius_m) + "," +
            std::to_string(k.footprint_radius_m) + ",";
        if (k.cone_count == 0) courses << head << ",\n";
        for (int i = 0; i < k.cone_count; ++i) {
          courses << head << k.cones[static_cast<std::size_t>(i)].x_m << ","
                  << k.cones[static_cast<std::size_t>(i)].y_m << "\n";
        }
      }
      courses.close();
      std::ofstream(out_dir + "/report.md") << se::report_markdown(summary, h, ctx);
      std::printf("wrote %s/report.md\n", out_dir.c_str());
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "satyrr_experiment: %s\n", e.what());
    return 2;
  }
}
