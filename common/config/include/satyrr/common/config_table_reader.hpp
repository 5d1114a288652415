#pragma once
// The YAML walk of a config struct's field table (satyrr/common/config_fields.hpp): each key
// read through the ConfigSection with its range (file:line: key errors as ConfigSection
// gives them), each section read the same way and finished, then the struct's cross-field
// rules (a rule's failure at its key's line), then finish() (unknown keys refused).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "satyrr/common/config_fields.hpp"
#include "satyrr/common/config_reader.hpp"

namespace satyrr::config {

template <class C>
void read_table(ConfigSection& s, C& c);

// A rule's failure at `field` below `s` ("a.b.key": the line of key in section a.b;
// "cells[2].axis": the line of axis in element 2 of the list cells).
[[noreturn]] void fail_at(ConfigSection s, std::string_view field, const std::string& what);

// `path` taken relative to the folder of `file` when it is relative.
std::string resolve_relative_to_file(const std::string& path, const std::string& file);

class TableReader {
 public:
  explicit TableReader(ConfigSection& s) : s_(s) {}

  void number(const std::string& key, double& m, const Range& r, std::string_view) {
    m = s_.number(key, m, r);
  }
  void reciprocal(const std::string& key, std::string_view, double& m, const Range& r,
                  std::string_view) {
    const double v = s_.number(key, 1.0 / m, r);
    if (s_.has(key)) m = 1.0 / v;
  }
  void scaled(const std::string& key, std::string_view, double& m, double member_per_key,
              const Range& r, std::string_view) {
    const double v = s_.number(key, m / member_per_key, r);
    if (s_.has(key)) m = v * member_per_key;
  }
  template <class T>
  void integer(const std::string& key, T& m, std::int64_t min, std::int64_t max, std::string_view) {
    m = static_cast<T>(s_.integer(key, static_cast<std::int64_t>(m), min, max));
  }
  template <class T>
  void integers(const std::string& key, std::vector<T>& m, std::int64_t min, std::int64_t max,
                std::string_view) {
    const std::vector<std::int64_t> v =
        s_.integers(key, std::vector<std::int64_t>(m.begin(), m.end()), min, max);
    m.assign(v.begin(), v.end());
  }
  void boolean(const std::string& key, bool& m, std::string_view) { m = s_.boolean(key, m); }
  void string(const std::string& key, std::string& m, std::string_view, fields::StringOpts o = {}) {
    std::string v = s_.string(key, m);
    if (o.non_empty_why != nullptr && v.empty()) s_.fail(key, o.non_empty_why);
    if (o.path_relative_to_file) v = resolve_relative_to_file(v, s_.file());
    m = std::move(v);
  }
  template <class E, std::size_t N>
  void choice(const std::string& key, E& m, const fields::Named<E> (&names)[N], std::string_view) {
    std::vector<std::string> words;
    std::string current;
    for (const auto& n : names) {
      words.emplace_back(n.name);
      if (n.value == m && current.empty()) current = n.name;
    }
    const std::string got = s_.choice(key, current, words);
    for (const auto& n : names) {
      if (got == n.name) m = n.value;
    }
  }
  void required(const std::string& key, double& m, const Range& r, std::string_view) {
    m = s_.required_number(key, r);
  }
  template <class A>
  void numbers(const std::string& key, A& m, const Range& r, std::string_view) {
    constexpr std::size_t n = fields::fixed_size_v<A>;
    std::vector<double> given(n);
    for (std::size_t i = 0; i < n; ++i) given[i] = fields::element(m, i);
    const std::vector<double> v = s_.numbers(key, given, n, r);
    for (std::size_t i = 0; i < n; ++i) fields::element(m, i) = v[i];
  }
  template <class S>
  void section(const std::string& key, S& m, std::string_view) {
    ConfigSection sub = s_.section(key);
    read_table(sub, m);
  }
  template <class Fn>
  void group(const std::string& key, std::string_view, Fn&& fn) {
    ConfigSection sub = s_.section(key);
    TableReader r(sub);
    fn(r);
    sub.finish();
  }
  template <class Fn>
  void list(const std::string& key, std::size_t n, const fields::ListCount& count, std::string_view,
            Fn&& fn) {
    std::vector<ConfigSection> subs = s_.sections(key);
    if (subs.size() != n) s_.fail(key, count.text(subs.size()));
    elements(subs, fn);
  }
  template <class Fn>
  void list_up_to(const std::string& key, int& count, std::size_t max, const fields::ListCount& c,
                  std::string_view, Fn&& fn) {
    std::vector<ConfigSection> subs = s_.sections(key);
    if (subs.size() > max) s_.fail(key, c.text(subs.size()));
    count = static_cast<int>(subs.size());
    elements(subs, fn);
  }

 private:
  template <class Fn>
  static void elements(std::vector<ConfigSection>& subs, Fn& fn) {
    for (std::size_t i = 0; i < subs.size(); ++i) {
      TableReader r(subs[i]);
      fn(r, i);
      subs[i].finish();
    }
  }

  ConfigSection& s_;
};

// Reads `c`'s table from `s` (absent keys keep c's values: its defaults), then its rules, and
// leaves s open: for a parser that reads further keys of s by hand (a pilot profile's maps),
// then calls s.finish().
template <class C>
void read_fields(ConfigSection& s, C& c) {
  TableReader r(s);
  visit_fields(r, c);
  fields::run_rules(c, fields::RuleCheck([&s](std::string_view field, const std::string& what) {
                      fail_at(s, field, what);
                    }));
}

// read_fields, then s.finish() (unknown keys refused). Parsers end with
// `return validated(s, c);`.
template <class C>
void read_table(ConfigSection& s, C& c) {
  read_fields(s, c);
  s.finish();
}

}  // namespace satyrr::config
