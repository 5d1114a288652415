#include "satyrr/experiment/course.hpp"

#include "satyrr/common/field_check.hpp"

namespace satyrr::experiment {

void Course::validate() const {
  const FieldCheck f("course");
  f.range("finish_x_m", finish_x_m, Range::closed(0.5, 50.0));
  f.range("countdown_s", countdown_s, Range::closed(0.0, 10.0));
  f.range("timeout_s", timeout_s, Range::closed(1.0, 300.0));
  f.range("settle_after_line_s", settle_after_line_s, Range::closed(0.0, 10.0));
  f.require(region_x_min_m < 0.0 && region_x_max_m > finish_x_m, "region_x_m",
            "must contain the start (x = 0) and the finish line");
  f.require(region_y_min_m < 0.0 && region_y_max_m > 0.0, "region_y_m",
            "must contain the start (y = 0)");
  f.range("cone_radius_m", cone_radius_m, Range::closed(0.0, 1.0));
  f.range("footprint_radius_m", footprint_radius_m, Range::closed(0.0, 1.0));
  f.range("unstable_pitch_rad", unstable_pitch_rad, Range::closed(0.05, 1.5));
  f.require(cone_count >= 0 && cone_count <= kMaxCones, "cones", "at most 8 cones");
  for (int i = 0; i < cone_count; ++i) {
    const Cone& c = cones[static_cast<std::size_t>(i)];
    f.require(c.x_m > 0.0 && c.x_m < finish_x_m, "cones.x_m",
              "a cone must lie between the start and the finish line");
    f.require(c.y_m > region_y_min_m && c.y_m < region_y_max_m, "cones.y_m",
              "a cone must lie inside the region");
    f.require(c.pass_side >= -1 && c.pass_side <= 1, "cones.pass", "must be left, right or either");
    if (i > 0)
      f.require(c.x_m > cones[static_cast<std::size_t>(i - 1)].x_m, "cones.x_m",
                "cones in order along x");
  }
}

}  // namespace satyrr::experiment
