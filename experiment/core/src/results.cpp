#include "satyrr/experiment/results.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace satyrr::experiment {

const char* to_string(SpeedBound b) noexcept {
  switch (b) {
    case SpeedBound::kPilot:
      return "pilot";
    case SpeedBound::kMapping:
      return "mapping";
    case SpeedBound::kCap:
      return "cap";
    case SpeedBound::kMotor:
      return "motor";
  }
  return "?";
}

std::vector<CombinationSummary> summarise(const std::vector<RunResult>& runs) {
  std::vector<CombinationSummary> out;
  for (const RunResult& r : runs) {
    auto it = std::find_if(out.begin(), out.end(), [&](const CombinationSummary& s) {
      return s.combination == r.combination;
    });
    if (it == out.end()) {
      out.push_back({});
      it = out.end() - 1;
      it->combination = r.combination;
    }
    CombinationSummary& s = *it;
    ++s.runs;
    if (!r.success) {
      ++s.failures[static_cast<std::size_t>(r.failure)];
      continue;
    }
    const double n = ++s.successes;
    s.ct_min_s = n == 1 ? r.completion_time_s : std::min(s.ct_min_s, r.completion_time_s);
    s.ct_max_s = n == 1 ? r.completion_time_s : std::max(s.ct_max_s, r.completion_time_s);
    s.ct_mean_s += (r.completion_time_s - s.ct_mean_s) / n;
    s.path_mean_m += (r.path_length_m - s.path_mean_m) / n;
    s.odometry_mean_m += (r.odometry_length_m - s.odometry_mean_m) / n;
    s.max_speed_mps = std::max(s.max_speed_mps, r.max_speed_mps);
    s.max_pitch_rad = std::max(s.max_pitch_rad, r.max_pitch_rad);
    ++s.speed_bounds[static_cast<std::size_t>(r.speed_bound)];
  }
  return out;
}

namespace {
std::string fixed(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}
std::string failures_text(const CombinationSummary& s) {
  std::string t;
  for (int f = 1; f < kFailureClasses; ++f) {
    const int n = s.failures[static_cast<std::size_t>(f)];
    if (n == 0) continue;
    if (!t.empty()) t.append(", ");
    t.append(to_string(static_cast<Failure>(f))).append(" ").append(std::to_string(n));
  }
  return t.empty() ? std::string("-") : t;
}
std::string bounds_text(const CombinationSummary& s) {
  std::string t;
  for (int b = 0; b < 4; ++b) {
    const int n = s.speed_bounds[static_cast<std::size_t>(b)];
    if (n == 0) continue;
    if (!t.empty()) t.append(", ");
    t.append(to_string(static_cast<SpeedBound>(b))).append(" ").append(std::to_string(n));
  }
  return t.empty() ? std::string("-") : t;
}
}  // namespace

std::string results_markdown(const std::vector<CombinationSummary>& all) {
  std::ostringstream o;
  o << "| combination | runs | ok | CT mean (s) | CT min (s) | CT max (s) | path (m) | odometry "
       "(m) | max speed (m/s) "
       "| max pitch (deg) | failed | failures by class | speed bound by |\n";
  o << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const CombinationSummary& s : all) {
    const bool ok = s.successes > 0;
    o << "| " << s.combination << " | " << s.runs << " | " << s.successes << " | "
      << (ok ? fixed(s.ct_mean_s, 2) : "-") << " | " << (ok ? fixed(s.ct_min_s, 2) : "-") << " | "
      << (ok ? fixed(s.ct_max_s, 2) : "-") << " | " << (ok ? fixed(s.path_mean_m, 2) : "-") << " | "
      << (ok ? fixed(s.odometry_mean_m, 2) : "-") << " | " << fixed(s.max_speed_mps, 2) << " | "
      << fixed(s.max_pitch_rad * 57.2957795, 1) << " | " << (s.runs - s.successes) << " | "
      << failures_text(s) << " | " << bounds_text(s) << " |\n";
  }
  return o.str();
}

std::string results_csv(const std::vector<CombinationSummary>& all) {
  std::ostringstream o;
  o << "combination,runs,successes,ct_mean_s,ct_min_s,ct_max_s,path_mean_m,odometry_mean_m,max_"
       "speed_mps,max_pitch_rad";
  for (int f = 1; f < kFailureClasses; ++f) o << ",failed_" << to_string(static_cast<Failure>(f));
  for (int b = 0; b < 4; ++b) o << ",bound_" << to_string(static_cast<SpeedBound>(b));
  o << "\n";
  for (const CombinationSummary& s : all) {
    o << s.combination << "," << s.runs << "," << s.successes << "," << fixed(s.ct_mean_s, 4) << ","
      << fixed(s.ct_min_s, 4) << "," << fixed(s.ct_max_s, 4) << "," << fixed(s.path_mean_m, 4)
      << "," << fixed(s.odometry_mean_m, 4) << "," << fixed(s.max_speed_mps, 4) << ","
      << fixed(s.max_pitch_rad, 4);
    for (int f = 1; f < kFailureClasses; ++f) o << "," << s.failures[static_cast<std::size_t>(f)];
    for (int b = 0; b < 4; ++b) o << "," << s.speed_bounds[static_cast<std::size_t>(b)];
    o << "\n";
  }
  return o.str();
}

std::string runs_csv(const std::vector<RunResult>& runs) {
  std::ostringstream o;
  o << "combination,run,seed,success,failure,ct_s,path_m,odometry_m,max_speed_mps,max_pitch_rad,"
       "min_cone_clearance_m,"
       "initial_backward_m,speed_bound,trace\n";
  for (const RunResult& r : runs) {
    o << r.combination << "," << r.run << "," << r.seed << "," << (r.success ? 1 : 0) << ","
      << to_string(r.failure) << "," << fixed(r.completion_time_s, 4) << ","
      << fixed(r.path_length_m, 4) << "," << fixed(r.odometry_length_m, 4) << ","
      << fixed(r.max_speed_mps, 4) << "," << fixed(r.max_pitch_rad, 4) << ","
      << fixed(r.min_cone_clearance_m, 4) << "," << fixed(r.initial_backward_m, 4) << ","
      << to_string(r.speed_bound) << "," << r.trace_file << "\n";
  }
  return o.str();
}

}  // namespace satyrr::experiment
