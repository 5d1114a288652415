#include "satyrr/experiment/course.hpp"

#include "satyrr/common/field_check.hpp"

namespace satyrr::experiment {

void Course::validate() const {
  const FieldCheck f("course");
  fields::validate_fields(*this, f);
  f.require(region_x_m[0] < 0.0 && region_x_m[1] > finish_x_m, "region_x_m",
            "must contain the start (x = 0) and the finish line");
  f.require(region_y_m[0] < 0.0 && region_y_m[1] > 0.0, "region_y_m",
            "must contain the start (y = 0)");
  for (int i = 0; i < cone_count; ++i) {
    const Cone& c = cones[static_cast<std::size_t>(i)];
    f.require(c.x_m > 0.0 && c.x_m < finish_x_m, "cones.x_m",
              "a cone must lie between the start and the finish line");
    f.require(c.y_m > region_y_m[0] && c.y_m < region_y_m[1], "cones.y_m",
              "a cone must lie inside the region");
    f.require(c.pass_side >= -1 && c.pass_side <= 1, "cones.pass", "must be left, right or either");
    if (i > 0)
      f.require(c.x_m > cones[static_cast<std::size_t>(i - 1)].x_m, "cones.x_m",
                "cones in order along x");
  }
}

}  // namespace satyrr::experiment
