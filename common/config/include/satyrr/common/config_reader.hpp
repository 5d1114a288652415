#pragma once
// YAML configuration -> validated structs.
//
// Every value is read through a ConfigSection, which knows the file, the key path and the
// line of each node. Reading a key marks it as used; finish() then rejects any key that was
// not read, so a typo is an error rather than a silently ignored setting. All errors are
// ConfigError, whose message names the file, the line and the key:
//     robot.yaml:12: loop.rate_hz: must be > 0 (got -5)
// Refused as well, for every file read here (agent configs, model, devices, pilot files and
// scripts) and every --set override:
//   - a key given twice in one mapping (at the second one's line);
//   - a key with an empty value (`key:`, `key: ~`) where a value is read: leaving a key
//     empty does not select its default (remove the key for that). An empty section is
//     allowed: all its keys take their defaults;
//   - a number with a leading zero (010: octal 8 in YAML 1.1, ten elsewhere); 0x.. hex
//     integers are read as hex;
//   - a file over kMaxConfigFileBytes (1 MiB), and a path that is not a regular file
//     (/dev/zero, a FIFO, a directory: refused before anything is read).
// Parsing happens at start-up only; nothing here is used inside a loop step.
//
// The parsers of the cores' configs live in config libraries beside their core
// (satyrr::robot_control_config, satyrr::hmi_core_config, ...): each reads and checks its keys
// here, then returns validated(section, config), so the core's own validate() runs too.
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "satyrr/common/range.hpp"

namespace satyrr::config {

// Largest config file (and --set value) accepted, in bytes.
inline constexpr std::size_t kMaxConfigFileBytes = std::size_t{1} << 20;

class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, int line, std::string key, const std::string& what);
  const std::string& file() const { return file_; }
  int line() const { return line_; }  // 1-based; 0 when unknown
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
};

// Value intervals are satyrr::Range (satyrr/common/range.hpp), shared with the cores'
// validate() functions.
using Range = satyrr::Range;

class ConfigSection {
 public:
  // Loads a file; missing file, not a regular file, over 1 MiB, YAML syntax error, empty
  // file, a non-mapping top level or a duplicate key are ConfigErrors.
  static ConfigSection load_file(const std::string& path);
  static ConfigSection load_string(const std::string& text, const std::string& name);
  // As load_file, then applies command-line overrides "a.b.c=value" (value in YAML syntax,
  // e.g. "goal.enabled=false", "realtime.cpu_affinity=[1]"); a malformed override is a
  // ConfigError naming it. Overridden keys are validated like any other.
  static ConfigSection load_file(const std::string& path,
                                 const std::vector<std::string>& overrides);

  // Child mapping. An absent or empty key gives an empty section (all defaults).
  ConfigSection section(const std::string& key);
  // The key is present (an empty value is a ConfigError, as when it is read).
  bool has(const std::string& key) const;

  double number(const std::string& key, double default_value, Range range = Range::any());
  double required_number(const std::string& key, Range range = Range::any());
  std::int64_t integer(const std::string& key, std::int64_t default_value, std::int64_t min,
                       std::int64_t max);
  bool boolean(const std::string& key, bool default_value);
  std::string string(const std::string& key, const std::string& default_value);
  // One of a fixed set of words.
  std::string choice(const std::string& key, const std::string& default_value,
                     const std::vector<std::string>& choices);
  // A list of numbers. expected_size 0 means any length.
  std::vector<double> numbers(const std::string& key, const std::vector<double>& default_value,
                              std::size_t expected_size = 0, Range range = Range::any());
  std::vector<std::int64_t> integers(const std::string& key,
                                     const std::vector<std::int64_t>& default_value,
                                     std::int64_t min, std::int64_t max);
  std::vector<std::string> strings(const std::string& key,
                                   const std::vector<std::string>& default_value);
  // A list of mappings.
  std::vector<ConfigSection> sections(const std::string& key);

  // Rejects keys that were never read. Call once the section has been parsed.
  void finish() const;

  // Error at this section's line (or at `key`'s line when present).
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  int line() const;

 private:
  ConfigSection(YAML::Node node, std::string file, std::string path, bool present);
  // Marks `key` as read. Absent: nullopt. Present but empty (`key:`, ~, null): a
  // ConfigError when a value is needed, else nullopt.
  std::optional<YAML::Node> lookup(const std::string& key, bool value_needed = true);
  std::string full_key(const std::string& key) const;
  int line_of(const std::string& key) const;
  double to_double(const YAML::Node& n, const std::string& key) const;
  std::int64_t to_integer(const YAML::Node& n, const std::string& key) const;
  void check_range(const std::string& key, double v, const Range& range) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  bool present_;
  std::shared_ptr<std::set<std::string>> used_;
};

// The last step of a parser: runs `config.validate()` (the core's checks, which also guard
// configs built in code) and turns its std::invalid_argument into a ConfigError at the line
// of `section`. The parser has checked every key with its own line before, so this only
// fires for what the parser does not check itself.
template <class Config>
Config validated(const ConfigSection& section, Config config) {
  try {
    config.validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(section.file(), section.line(), "", e.what());
  }
  return config;
}

}  // namespace satyrr::config
