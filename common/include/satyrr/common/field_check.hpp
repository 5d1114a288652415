#pragma once
// The checks inside a config struct's validate() (setup only, never in a loop step). A
// failed check throws std::invalid_argument naming the field, by its path from the config's
// root (spelled like its YAML key where it has one), and the bad value:
//     control.reference.top_speed_mps: must be > 0 (got -1)
// The wording is the YAML reader's (satyrr::config) without the file and line, so a config
// built in code (defaults, tests, benchmarks) is refused for the same reasons as a file.
#include <cstdint>
#include <string>
#include <string_view>

#include "satyrr/common/range.hpp"

namespace satyrr {

class FieldCheck {
 public:
  explicit FieldCheck(std::string path) : path_(std::move(path)) {}

  // The check of a nested struct or list element: path "<path>.<name>" ("cells[2]" as name).
  FieldCheck at(std::string_view name) const { return FieldCheck(name_of(name)); }

  // A finite value inside `range`.
  void range(std::string_view field, double value, const Range& range) const;
  // An integer inside [min, max].
  void range(std::string_view field, std::int64_t value, std::int64_t min, std::int64_t max) const;
  // `what` says what the value must be, e.g. "must not exceed max_speed_mps".
  void require(bool ok, std::string_view field, std::string_view what) const {
    if (!ok) fail(field, what);
  }
  // Throws std::invalid_argument "<path>.<field>: <what>" ("<path>: <what>" for an empty field).
  [[noreturn]] void fail(std::string_view field, std::string_view what) const;

  std::string name_of(std::string_view field) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace satyrr
