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

#include "satyrr/common/config_fields.hpp"
#include "satyrr/common/range.hpp"

namespace satyrr::experiment {

struct Cone {
  double x_m = 0.0;
  double y_m = 0.0;
  int pass_side = 0;  // +1: the robot passes left of it (y > cone), -1: right, 0: either
};

inline constexpr int kMaxCones = 8;

struct Course {
  std::string name;
  double finish_x_m = 4.0;                      // paper: start 4 m before the finish line
  double countdown_s = 3.0;                     // paper: CT counts from the end of a 3 s countdown
  double timeout_s = 30.0;                      // CT above: failed (timeout)
  double settle_after_line_s = 2.0;             // must stay stable this long after the line
  std::array<double, 2> region_x_m{-1.0, 7.0};  // [min, max]
  std::array<double, 2> region_y_m{-1.0, 1.0};
  double cone_radius_m = 0.12;
  double footprint_radius_m = 0.16;  // robot: half the 0.26 m track + half a wheel's width
  int cone_count = 0;
  std::array<Cone, kMaxCones> cones{};
  // Stability after the line: |pitch| beyond this is "unstable" (as is a fall).
  double unstable_pitch_rad = 0.35;

  // The table's ranges, then the region and the cones against the finish line (those rules
  // here only, reported by the loader's validated()); throws std::invalid_argument naming the
  // field and the value.
  void validate() const;
};

// The field tables of a course file (deploy/experiments/*.yaml, its top level): each key once;
// the member initialisers are the defaults.
inline constexpr fields::Named<int> kPassSideNames[] = {{"left", 1}, {"right", -1}, {"either", 0}};

template <class V, fields::Of<Cone> C>
void visit_fields(V& v, C& c) {
  v.required("x_m", c.x_m, Range::any(), "along the course, between the start and the line");
  v.required("y_m", c.y_m, Range::any(), "across the course, inside the region");
  v.choice("pass", c.pass_side, kPassSideNames,
           "the side the robot passes it on (left: y > the cone's)");
}

template <class V, fields::Of<Course> C>
void visit_fields(V& v, C& c) {
  v.string("name", c.name, "the course's name in the results");
  v.number("finish_x_m", c.finish_x_m, Range::closed(0.5, 50.0),
           "the finish line x = finish_x_m (the start is the origin, heading +x)");
  v.number("countdown_s", c.countdown_s, Range::closed(0.0, 10.0),
           "the completion time counts from the end of the countdown");
  v.number("timeout_s", c.timeout_s, Range::closed(1.0, 300.0),
           "a run not across the line by then failed (timeout)");
  v.number("settle_after_line_s", c.settle_after_line_s, Range::closed(0.0, 10.0),
           "the robot must stay stable this long after the line");
  v.numbers("region_x_m", c.region_x_m, Range::any(),
            "[min, max]: the region must contain the start and the line");
  v.numbers("region_y_m", c.region_y_m, Range::any(), "[min, max]: must contain the start");
  v.number("cone_radius_m", c.cone_radius_m, Range::closed(0.0, 1.0), "cones are circles");
  v.number("footprint_radius_m", c.footprint_radius_m, Range::closed(0.0, 1.0),
           "the robot touches a cone closer than cone_radius_m + footprint_radius_m");
  v.number("unstable_pitch_rad", c.unstable_pitch_rad, Range::closed(0.05, 1.5),
           "|pitch| beyond this after the line is unstable (as is a fall)");
  v.list_up_to("cones", c.cone_count, static_cast<std::size_t>(kMaxCones), {"at most 8 cones"},
               "the cones, in order along x",
               [&c](auto& e, std::size_t i) { visit_fields(e, c.cones[i]); });
}

}  // namespace satyrr::experiment
