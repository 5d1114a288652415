#pragma once
// A course of the paper's experiments (Sec. IV, Fig. 9): the robot starts at the origin
// heading +x, 4 m before the finish line, and must cross the line x = finish_x_m inside the
// region, without touching a cone, without falling, and stay stable for settle_after_line_s
// after the line. Cones are circles; the robot touches one when its wheel axle's centre comes
// closer than cone_radius_m + footprint_radius_m. The weave's gates say on which side the
// robot passes each cone (the pilot's plan and the judge's "passed on its side" check).
// Parsed from deploy/experiments/*.yaml (experiment_config_yaml.hpp); validate() checks it.
#include <array>
#include <string>

namespace satyrr::experiment {

struct Cone {
  double x_m = 0.0;
  double y_m = 0.0;
  int pass_side = 0;  // +1: the robot passes left of it (y > cone), -1: right, 0: either
};

inline constexpr int kMaxCones = 8;

struct Course {
  std::string name;
  double finish_x_m = 4.0;           // paper: start 4 m before the finish line
  double countdown_s = 3.0;          // paper: CT counts from the end of a 3 s countdown
  double timeout_s = 30.0;           // CT above: failed (timeout)
  double settle_after_line_s = 2.0;  // must stay stable this long after the line
  double region_x_min_m = -1.0, region_x_max_m = 7.0;
  double region_y_min_m = -1.0, region_y_max_m = 1.0;
  double cone_radius_m = 0.12;
  double footprint_radius_m = 0.16;  // robot: half the 0.26 m track + half a wheel's width
  int cone_count = 0;
  std::array<Cone, kMaxCones> cones{};
  // Stability after the line: |pitch| beyond this is "unstable" (as is a fall).
  double unstable_pitch_rad = 0.35;

  // Throws std::invalid_argument naming the field and the value.
  void validate() const;
};

}  // namespace satyrr::experiment
