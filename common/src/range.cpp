#include "satyrr/common/range.hpp"

#include <cmath>
#include <sstream>

namespace satyrr {

bool Range::contains(double v) const {
  const bool lo_ok = min_inclusive ? v >= min : v > min;
  const bool hi_ok = max_inclusive ? v <= max : v < max;
  return lo_ok && hi_ok;
}

std::string Range::describe() const {
  std::ostringstream os;
  const bool has_lo = std::isfinite(min);
  const bool has_hi = std::isfinite(max);
  if (has_lo && has_hi) {
    os << "must be in " << (min_inclusive ? '[' : '(') << min << ", " << max
       << (max_inclusive ? ']' : ')');
  } else if (has_lo) {
    os << "must be " << (min_inclusive ? ">= " : "> ") << min;
  } else if (has_hi) {
    os << "must be " << (max_inclusive ? "<= " : "< ") << max;
  } else {
    os << "must be finite";
  }
  return os.str();
}

}  // namespace satyrr
