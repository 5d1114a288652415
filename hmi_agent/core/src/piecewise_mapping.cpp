#include "satyrr/hmi/piecewise_mapping.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "satyrr/common/field_check.hpp"

namespace satyrr::hmi {
namespace {

double sgn(double u) noexcept { return u < 0.0 ? -1.0 : 1.0; }

}  // namespace

std::string map_value_text(double v) {
  std::ostringstream o;
  o.precision(9);
  o << v;
  return o.str();
}

bool map_values_agree(double a, double b) noexcept {
  constexpr double kRelTol = 1e-6;
  return std::fabs(a - b) <= kRelTol * std::max(1.0, std::fabs(b));
}

double TwoSlopeMap::operator()(double u) const noexcept {
  if (!std::isfinite(u)) return 0.0;
  const double a = std::fabs(u);
  if (a < dead_band) return 0.0;
  if (a < switch_point) return sgn(u) * slope_1 * (a - dead_band);
  if (a < input_max) return sgn(u) * (slope_2 * (a - switch_point) + c_swp);
  return sgn(u) * output_max;
}

double TiltMap::operator()(double u) const noexcept {
  if (!std::isfinite(u)) return 0.0;
  const double a = std::fabs(u);
  if (a < dead_band) return 0.0;
  if (a < input_max) return sgn(u) * slope * (a - dead_band);
  return sgn(u) * output_max;
}

void TwoSlopeMap::validate(const std::string& path) const {
  const FieldCheck f(path);
  f.range("dead_band", dead_band, Range::non_negative());
  f.range("slope_1", slope_1, Range::positive());
  f.range("switch_point", switch_point, Range::positive());
  f.range("output_max", output_max, Range::positive());
  f.require(switch_point > dead_band, "switch_point",
            "must be greater than dead_band (" + map_value_text(dead_band) + ")");
  const double c = slope_1 * (switch_point - dead_band);
  f.require(map_values_agree(c_swp, c), "c_swp",
            "must be slope_1 * (switch_point - dead_band) = " + map_value_text(c));
  f.require(c_swp < output_max, "output_max",
            "slope_1 * (switch_point - dead_band) = " + map_value_text(c_swp) +
                " already reaches output_max: the second section would never be used");
  f.range("slope_2", slope_2, Range::positive());
  f.range("input_max", input_max, Range::positive());
  f.require(input_max > switch_point, "input_max", "must be greater than switch_point");
  f.require(map_values_agree(slope_2 * (input_max - switch_point) + c_swp, output_max), "input_max",
            "contradicts slope_2: continuity at the saturation point needs "
            "slope_2 * (input_max - switch_point) + c_swp = output_max");
}

void TiltMap::validate(const std::string& path) const {
  const FieldCheck f(path);
  f.range("dead_band", dead_band, Range::non_negative());
  f.range("input_max", input_max, Range::positive());
  f.require(input_max > dead_band, "input_max", "must be greater than dead_band");
  f.range("slope", slope, Range::positive());
  f.range("output_max", output_max, Range{0.0, 0.5, false, true});
  const double derived = slope * (input_max - dead_band);
  f.require(map_values_agree(output_max, derived), "output_max",
            "contradicts slope: continuity at input_max needs output_max = slope * (input_max - "
            "dead_band) = " +
                map_value_text(derived));
}

}  // namespace satyrr::hmi
