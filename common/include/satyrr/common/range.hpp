#pragma once
// A closed or open numeric interval: the one vocabulary of value checks. The YAML reader
// (satyrr::config) checks each key against one, with the key's file and line; the cores'
// validate() functions check the same intervals on configs built in code (FieldCheck).
#include <limits>
#include <string>

namespace satyrr {

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = true;
  bool max_inclusive = true;

  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), false, true}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), true, true}; }
  static Range closed(double lo, double hi) { return {lo, hi, true, true}; }
  static Range any() { return {}; }
  bool contains(double v) const;
  // "must be in [0, 1)", "must be > 0", ... ("must be finite" for any()).
  std::string describe() const;
};

}  // namespace satyrr
