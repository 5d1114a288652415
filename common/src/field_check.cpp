#include "satyrr/common/field_check.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace satyrr {

std::string FieldCheck::name_of(std::string_view field) const {
  std::string n = path_;
  if (!field.empty()) {
    if (!n.empty()) n += '.';
    n += field;
  }
  return n;
}

void FieldCheck::fail(std::string_view field, std::string_view what) const {
  const std::string name = name_of(field);
  throw std::invalid_argument(name.empty() ? std::string(what) : name + ": " + std::string(what));
}

void FieldCheck::range(std::string_view field, double value, const Range& range) const {
  std::ostringstream os;
  if (!std::isfinite(value)) {
    os << "must be a finite number (got " << value << ")";
    fail(field, os.str());
  }
  if (!range.contains(value)) {
    os << range.describe() << " (got " << value << ")";
    fail(field, os.str());
  }
}

void FieldCheck::range(std::string_view field, std::int64_t value, std::int64_t min,
                       std::int64_t max) const {
  if (value < min || value > max) {
    fail(field, "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "] (got " +
                    std::to_string(value) + ")");
  }
}

}  // namespace satyrr
