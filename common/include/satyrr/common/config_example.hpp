#pragma once
// The commented example YAML of a config struct's field table
// (satyrr/common/config_fields.hpp): every key with its default (the value in the struct
// given), its range and its why, sections nested. Setup/tools only.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "satyrr/common/config_fields.hpp"
#include "satyrr/common/range.hpp"

namespace satyrr::fields {

// Shortest text that reads back as `v` (17 significant digits at most).
std::string format_number(double v);
// 1 / v to 15 significant digits (a rate from its period: 833, not 833.0000000000001).
std::string format_reciprocal(double v);

// v to 15 significant digits (50, not 50.00000000000001).
std::string format_scaled(double v);

// Comment lines are wrapped to this width.
inline constexpr std::size_t kExampleColumns = 100;

class ExampleWriter {
 public:
  ExampleWriter(std::string& out, int indent) : out_(out), indent_(indent) {}

  void number(std::string_view key, double m, const Range& r, std::string_view why) {
    entry(key, format_number(m), why, r.describe());
  }
  void reciprocal(std::string_view key, std::string_view, double m, const Range& r,
                  std::string_view why) {
    entry(key, format_reciprocal(m), why, r.describe());
  }
  void scaled(std::string_view key, std::string_view, double m, double member_per_key,
              const Range& r, std::string_view why) {
    entry(key, format_scaled(m / member_per_key), why, r.describe());
  }
  template <class T>
  void integer(std::string_view key, const T& m, std::int64_t min, std::int64_t max,
               std::string_view why) {
    entry(key, std::to_string(static_cast<std::int64_t>(m)), why,
          "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  template <class T>
  void integers(std::string_view key, const std::vector<T>& m, std::int64_t min, std::int64_t max,
                std::string_view why) {
    std::string list = "[";
    for (std::size_t i = 0; i < m.size(); ++i) {
      list += (i == 0 ? "" : ", ") + std::to_string(static_cast<std::int64_t>(m[i]));
    }
    entry(key, list + "]", why,
          "integers in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  void boolean(std::string_view key, bool m, std::string_view why) {
    entry(key, m ? "true" : "false", why, "true or false");
  }
  void string(std::string_view key, const std::string& m, std::string_view why, StringOpts o = {}) {
    std::string what = o.path_relative_to_file ? "a path, relative to this file's folder" : "";
    if (o.non_empty_why != nullptr) what += what.empty() ? "not empty" : ", not empty";
    entry(key, quoted(m), why, what);
  }
  template <class E, std::size_t N>
  void choice(std::string_view key, const E& m, const Named<E> (&names)[N], std::string_view why) {
    std::string words;
    std::string current;
    for (const auto& n : names) {
      words += (words.empty() ? "" : ", ") + std::string(n.name);
      if (n.value == m && current.empty()) current = n.name;
    }
    entry(key, current, why, "one of {" + words + "}");
  }
  void required(std::string_view key, double m, const Range& r, std::string_view why) {
    entry(key, format_number(m), why, "required, " + r.describe());
  }
  template <class A>
  void numbers(std::string_view key, const A& m, const Range& r, std::string_view why) {
    constexpr std::size_t n = fixed_size_v<A>;
    std::string list = "[";
    for (std::size_t i = 0; i < n; ++i) {
      list += (i == 0 ? "" : ", ") + format_number(element(m, i));
    }
    entry(key, list + "]", why, std::to_string(n) + " numbers, each " + r.describe());
  }
  template <class S>
  void section(std::string_view key, const S& m, std::string_view why) {
    comment(why, "");
    out_ += std::string(static_cast<std::size_t>(indent_), ' ') + std::string(key) + ":\n";
    ExampleWriter sub(out_, indent_ + 2);
    visit_fields(sub, m);
  }
  template <class Fn>
  void group(std::string_view key, std::string_view why, Fn&& fn) {
    comment(why, "");
    out_ += std::string(static_cast<std::size_t>(indent_), ' ') + std::string(key) + ":\n";
    ExampleWriter sub(out_, indent_ + 2);
    fn(sub);
  }
  // Each element as "-" and its mapping below (an empty list as []).
  template <class Fn>
  void list(std::string_view key, std::size_t n, const ListCount& count, std::string_view why,
            Fn&& fn) {
    elements(key, n, why, count.why, fn);
  }
  template <class Fn>
  void list_up_to(std::string_view key, const int& count, std::size_t max, const ListCount&,
                  std::string_view why, Fn&& fn) {
    elements(key, static_cast<std::size_t>(count > 0 ? count : 0), why,
             "at most " + std::to_string(max), fn);
  }

 private:
  template <class Fn>
  void elements(std::string_view key, std::size_t n, std::string_view why, const std::string& what,
                Fn& fn) {
    comment(why, what);
    const std::string lead(static_cast<std::size_t>(indent_), ' ');
    out_ += lead + std::string(key) + (n == 0 ? ": []\n" : ":\n");
    for (std::size_t i = 0; i < n; ++i) {
      out_ += lead + "  -\n";
      ExampleWriter sub(out_, indent_ + 4);
      fn(sub, i);
    }
  }
  void comment(std::string_view why, const std::string& what);
  void entry(std::string_view key, const std::string& value, std::string_view why,
             const std::string& what);
  static std::string quoted(const std::string& s);

  std::string& out_;
  int indent_;
};

// `root_key:` then every field of `c` (its values as the defaults), two-space indented.
template <class C>
std::string example_yaml(std::string_view root_key, const C& c, std::string_view why = "") {
  std::string out;
  ExampleWriter w(out, 0);
  w.section(root_key, c, why);
  return out;
}

// Every field of `c` at the top level of a file (a file that is one config: harness.yaml).
template <class C>
std::string example_yaml_top(const C& c, std::string_view why = "") {
  std::string out = why.empty() ? "" : "# " + std::string(why) + "\n";
  ExampleWriter w(out, 0);
  visit_fields(w, c);
  return out;
}

}  // namespace satyrr::fields
