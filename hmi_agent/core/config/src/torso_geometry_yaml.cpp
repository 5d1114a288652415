#include <stdexcept>

#include "satyrr/hmi/hmi_config_yaml.hpp"

namespace satyrr::hmi {

// torso: {rest_point_m, harness_half_width_m, actuators: [2 x {base_m, min_length_m,
// max_length_m}]}
TorsoGeometry parse_torso_geometry(config::ConfigSection s) {
  using config::Range;
  TorsoGeometry g;
  const auto t0 = s.numbers("rest_point_m", {0.0, 0.0, 1.0}, 3, Range::closed(-3.0, 3.0));
  g.rest_point_m = Eigen::Vector3d(t0[0], t0[1], t0[2]);
  g.harness_half_width_m = s.number("harness_half_width_m", 0.15, Range{0.0, 0.5, false, true});
  auto acts = s.sections("actuators");
  if (acts.size() != 2) s.fail("actuators", "needs exactly 2 actuators (left, right)");
  for (std::size_t i = 0; i < 2; ++i) {
    const auto b = acts[i].numbers("base_m", {}, 3, Range::closed(-3.0, 3.0));
    g.base_m[i] = Eigen::Vector3d(b[0], b[1], b[2]);
    g.min_length_m[i] = acts[i].number("min_length_m", 0.35, Range::positive());
    g.max_length_m[i] = acts[i].number("max_length_m", 0.90, Range::positive());
    if (g.max_length_m[i] <= g.min_length_m[i])
      acts[i].fail("max_length_m", "must exceed min_length_m");
    acts[i].finish();
  }
  try {
    TorsoKinematics check(g);
  } catch (const std::invalid_argument& e) {
    s.fail("actuators", e.what());
  }
  s.finish();
  return config::validated(s, g);
}

}  // namespace satyrr::hmi
