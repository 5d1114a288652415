#pragma once
// report.md: the results table in the paper's form, the paper's own figures beside it
// (which of the model's parameters were fitted to which number; the rest are predictions),
// experiment 2's trend, the fidelity notes and the figures (PNG names satyrr_plot.py writes).
#include <string>
#include <vector>

#include "satyrr/experiment/harness_config.hpp"
#include "satyrr/experiment/results.hpp"

namespace satyrr::experiment {

struct ReportContext {
  std::string preset;
  std::string command_line;
  int successes_per_combination = 10;
  double wall_s = 0.0, simulated_s = 0.0;
  int jobs = 1;
  double oscillation_default_m = -1.0, oscillation_paper_profile_m = -1.0;  // < 0: not measured
};

std::string report_markdown(const std::vector<CombinationSummary>& s, const HarnessConfig& h,
                            const ReportContext& c);

}  // namespace satyrr::experiment
