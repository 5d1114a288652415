#include "report.hpp"

#include <cstdio>
#include <sstream>

namespace satyrr::experiment {
namespace {

std::string num(double v, int d) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", d, v);
  return b;
}

const CombinationSummary* find(const std::vector<CombinationSummary>& s, const std::string& name) {
  for (const auto& c : s) {
    if (c.combination == name) return &c;
  }
  return nullptr;
}

}  // namespace

std::string report_markdown(const std::vector<CombinationSummary>& s, const HarnessConfig& h,
                            const ReportContext& c) {
  std::ostringstream o;
  o << "# SATYRR telelocomotion experiment in simulation: " << c.preset << "\n\n";
  o << "Command: `" << c.command_line << "`  \n";
  o << "Each combination until " << c.successes_per_combination
    << " successful runs (failed runs counted on the way, as in the paper). "
    << "Whole chain lock-step in one process: simulated pilot -> HMI devices -> HmiLoop -> CDR -> "
       "transport model ("
    << num(h.transport.delay_s * 1e3, 1) << " ms + " << num(h.transport.jitter_s * 1e3, 1)
    << " ms jitter, " << num(h.transport.loss_probability * 100.0, 1)
    << " % loss) -> RobotLoop over the frame-level robot (plant at "
    << num(h.plant_integration_rate_hz, 0) << " Hz). " << num(c.simulated_s, 0)
    << " s simulated in " << num(c.wall_s, 1) << " s wall on " << c.jobs << " threads.\n\n";
  o << "## Results\n\n" << results_markdown(s) << "\n";
  o << "CT: from the end of the 3 s countdown to the wheel axle crossing the finish line. Path: "
       "true path from the "
       "go signal to the line; odometry: the robot's wheel odometry over the same span. Failures: "
       "fall, cone contact "
       "(axle within cone radius + footprint), region exit, wrong side of a cone, timeout, "
       "unstable within 2 s after "
       "the line. Speed bound: what limited the speed at the run's fastest moment (motor: wheel "
       "beyond the torque "
       "knee of the torque-speed curve; cap: the robot's top speed; mapping: the mapping's output "
       "limit; pilot: none, "
       "the pilot asked for no more).\n\n";
  if (c.preset == "paper-exp1") {
    o << "## Compared with the paper (pilot A, experiment 1)\n\n";
    o << "| figure | paper | simulation | status |\n|---|---|---|---|\n";
    auto best = [&](const char* m) {
      const auto* x = find(s, m);
      return x && x->successes > 0 ? x->ct_min_s : 0.0;
    };
    double best_js_cone = 1e9;
    for (const char* m : {"joystick-velocity-cone", "joystick-acceleration-cone"}) {
      if (const auto* x = find(s, m); x && x->successes > 0)
        best_js_cone = std::min(best_js_cone, x->ct_min_s);
    }
    auto mean_path = [&](const char* a, const char* b) {
      double sum = 0.0;
      int n = 0;
      for (const char* m : {a, b}) {
        if (const auto* x = find(s, m); x && x->successes > 0) {
          sum += x->path_mean_m * x->successes;
          n += x->successes;
        }
      }
      return n > 0 ? sum / n : 0.0;
    };
    o << "| straight line, HMI, best CT (paper: acceleration mapping) | 5.9 s | acceleration "
      << num(best("hmi-acceleration-straight"), 2) << " s, velocity "
      << num(best("hmi-velocity-straight"), 2)
      << " s | prediction (pilot A's 1.5 deg tilt limit alone needs >= 5.6 s for 4 m from rest in "
         "the acceleration "
         "mapping; the velocity mapping reaches 1.4 m/s at once and has no hesitation in the "
         "model) |\n";
    o << "| 3-cone, joystick, best CT | 9.2 s | " << num(best_js_cone, 2)
      << " s | FITTED (pilot A's planner.lateral_accel_mps2, one value for HMI and joystick) |\n";
    o << "| 3-cone, joystick, mean path | 5.03 m | "
      << num(mean_path("joystick-velocity-cone", "joystick-acceleration-cone"), 2)
      << " m | prediction (cone layout assumed, see three_cone_weave.yaml) |\n";
    o << "| 3-cone, HMI, mean path | 5.18 m | "
      << num(mean_path("hmi-velocity-cone", "hmi-acceleration-cone"), 2) << " m | prediction |\n";
    auto mean_ct = [&](const char* a, const char* b) {
      double sum = 0.0;
      int n = 0;
      for (const char* m : {a, b}) {
        if (const auto* x = find(s, m); x && x->successes > 0) {
          sum += x->ct_mean_s * x->successes;
          n += x->successes;
        }
      }
      return n > 0 ? sum / n : 0.0;
    };
    o << "| 3-cone mean CT, HMI vs joystick | HMI seconds slower | "
      << num(mean_ct("hmi-velocity-cone", "hmi-acceleration-cone"), 2) << " s vs "
      << num(mean_ct("joystick-velocity-cone", "joystick-acceleration-cone"), 2)
      << " s | prediction |\n";
    o << "| failed runs velocity / acceleration mapping | 18 / 7 | see table | prediction (the "
         "model has no "
         "learning or fatigue; failures come from its noise and limits only) |\n\n";
  }
  if (c.preset == "paper-exp2") {
    o << "## Experiment 2 trend (pilot B, velocity mapping, HMI)\n\n";
    o << "Paper: fixed gains (1.0 m/s) cone CT 12.65 s on day 1, 11.41 s on day 3 (learning); "
         "variable gains "
         "(+10/25/35 % by day 3) 8.79 s; no significant difference on the straight line (limited "
         "by the robot's "
         "1.4 m/s). The simulated pilot does not learn: the fixed-gain rows stand for every day; "
         "the variable-gain "
         "rows show what the gains alone do (a prediction).\n\n";
    o << "| gains | straight CT mean (s) | cone CT mean (s) |\n|---|---|---|\n";
    for (const char* g : {"B-fixed", "B-var+10%", "B-var+25%", "B-var+35%"}) {
      const auto* a = find(s, std::string(g) + "-straight");
      const auto* b = find(s, std::string(g) + "-cone");
      o << "| " << g << " | " << (a && a->successes ? num(a->ct_mean_s, 2) : "-") << " | "
        << (b && b->successes ? num(b->ct_mean_s, 2) : "-") << " |\n";
    }
    o << "\n";
  }
  o << "## Fidelity notes\n\n";
  o << "- The pilot is a model: a delayed (perception_delay_s: FPV video + visual reaction) noisy "
       "view of the true "
       "pose, a pure-pursuit plan through gates beside the cones, the inverse of its own mapping, "
       "and the simulated "
       "body's reaction lag and postural bandwidth (hmi_sim::SimulatedPilot) or a first-order hand "
       "lag (joystick). "
       "It has no dizziness, no fatigue, no learning between runs and no fear; it never misjudges "
       "where the wheels "
       "are (the paper's pilots sometimes did not notice a cone contact).\n";
  o << "- Fitted: pilot A's accepted turn speed (planner.lateral_accel_mps2 = 0.4 m/s^2, HMI and "
       "joystick alike) "
       "to the best 3-cone joystick CT (9.2 s), and the paper-matching oscillation profile to "
       "+-0.075 m. Everything "
       "else (delays, bandwidths, anticipation, noise, lean limits, pilot B's turn speed) is an "
       "assumption stated in "
       "deploy/experiments/harness.yaml, the mapping gains are the pilot profiles', the cone "
       "layout is assumed "
       "(three_cone_weave.yaml): every other number is a prediction.\n";
  o << "- The model fails only through its noise and limits: it has no fatigue or inattention, so "
       "it fails far less "
       "often than the paper's pilots (18 and 7 failed runs).\n";
  o << "- The robot's speed cap (control.reference.top_speed_mps = 1.4 m/s) is below the wheel's "
       "motor-speed limit "
       "(30 rad/s x 0.06 m = 1.8 m/s): a balancing robot at its motor limit could not roll faster "
       "to catch a forward "
       "lean. In the acceleration mapping the paper says the velocity is not limited; here the cap "
       "still holds it "
       "too (the reference generator caps xd_des in both mappings), and every run reports which "
       "limit bound it. "
       "The wheel overshoots the cap while the body un-leans (max speed in the table: the wheel "
       "axle's, up to "
       "~1.6 m/s), which is why the cap must stay below the motor limit.\n";
  if (c.oscillation_default_m >= 0.0) {
    o << "- Standing oscillation (paper: about +-0.075 m around the desired wheel position, from "
         "actuation delay and "
         "wheel friction; measured: half the wheel position's peak-to-peak over the last 60 % of "
         "12 s standing): "
         "default plant (robot_model.yaml: 0.5 ms actuation delay, 0.03 N m Coulomb) +-"
      << num(c.oscillation_default_m, 3)
      << " m; the paper-matching profile (harness.yaml paper_oscillation, chosen "
         "to reproduce it: actuation delay "
      << num(h.paper_oscillation_actuation_delay_s * 1e3, 1) << " ms, wheel Coulomb friction "
      << num(h.paper_oscillation_wheel_coulomb_nm, 2) << " N m) +-"
      << num(c.oscillation_paper_profile_m, 3) << " m. The runs above use the default plant.\n";
  }
  o << "- Not modelled: wheel slip (the paper's odometry drifts with it; here odometry and truth "
       "differ only by "
       "the encoders' quantisation and the turns), camera field of view, the cones as obstacles "
       "the robot can push.\n\n";
  o << "## Figures\n\n";
  o << "![paths](paths.png)\n\n![single run](single_run.png)\n\n![CT per combination](ct.png)\n";
  return o.str();
}

}  // namespace satyrr::experiment
