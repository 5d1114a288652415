#include <cmath>
#include <sstream>

#include "satyrr/hmi/hmi_config_yaml.hpp"

namespace satyrr::hmi {

// force_plate: {surface_height_m, max_condition_number, occupied_on_n, occupied_off_n,
//   home_cop_x_m, home_cop_y_m, cells: [6 x {position_m, axis, gain_n_per_v, offset_v, tare_n}]}
// Refuses a singular / ill-conditioned geometry with the file, line and key.
ForcePlateConfig parse_force_plate(config::ConfigSection s) {
  using config::Range;
  ForcePlateConfig c;
  c.surface_height_m = s.number("surface_height_m", 0.0, Range::closed(-0.2, 0.2));
  c.max_condition_number = s.number("max_condition_number", 1000.0, Range{1.0, 1e9, false, true});
  c.occupied_on_n = s.number("occupied_on_n", 250.0, Range::positive());
  c.occupied_off_n = s.number("occupied_off_n", 150.0, Range::positive());
  if (c.occupied_off_n >= c.occupied_on_n) s.fail("occupied_off_n", "must be below occupied_on_n");
  c.home_cop_x_m = s.number("home_cop_x_m", 0.0, Range::closed(-0.5, 0.5));
  c.home_cop_y_m = s.number("home_cop_y_m", 0.0, Range::closed(-0.5, 0.5));
  auto cells = s.sections("cells");
  if (cells.size() != 6)
    s.fail("cells", "needs exactly 6 load cells, got " + std::to_string(cells.size()));
  for (std::size_t i = 0; i < 6; ++i) {
    auto& cs = cells[i];
    auto& cell = c.cells[i];
    const auto p = cs.numbers("position_m", {}, 3, Range::closed(-2.0, 2.0));
    const auto u = cs.numbers("axis", {}, 3, Range::closed(-1.0, 1.0));
    cell.position_m = Eigen::Vector3d(p[0], p[1], p[2]);
    const Eigen::Vector3d axis(u[0], u[1], u[2]);
    if (std::fabs(axis.norm() - 1.0) > 0.01)
      cs.fail("axis", "must be a unit vector (norm within 1 %)");
    cell.axis = axis.normalized();
    cell.gain_n_per_v = cs.required_number("gain_n_per_v", Range{0.0, 1e6, false, true});
    cell.offset_v = cs.number("offset_v", 0.0, Range::closed(-100.0, 100.0));
    cell.tare_n = cs.number("tare_n", 0.0, Range::closed(-1000.0, 1000.0));
    cs.finish();
  }
  const double cond = force_plate_condition_number(c);
  if (!(cond <= c.max_condition_number)) {
    std::ostringstream o;
    o << "load-cell geometry is singular or ill-conditioned (condition number " << cond << " > "
      << c.max_condition_number << "): the six cells cannot resolve the wrench";
    s.fail("cells", o.str());
  }
  s.finish();
  return config::validated(s, c);
}

}  // namespace satyrr::hmi
