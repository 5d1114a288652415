#pragma once
// A config struct's one field table, and the check of configs built in code that walks it.
//
// Each config struct has ONE table, a function template beside the struct (pure core header):
//     template <class V, fields::Of<SafetyConfig> C>
//     void visit_fields(V& v, C& c) {
//       v.number("command_stale_s", c.command_stale_s, Range::closed(0.005, 5.0), "why ...");
//       v.section("arm", c.arm, "why ...");
//     }
// naming each key, the member it sets, its range and a one-line why; the member's
// initialiser is the single default. Cross-field rules live once too, in
//     void check_rules(const SafetyConfig& c, const fields::RuleCheck& r);
// (optional; found by argument-dependent lookup). Three walks read the same table:
//   - the YAML reader (satyrr::config::read_table, satyrr/common/config_table_reader.hpp):
//     file:line: key errors, unknown keys refused;
//   - validate_fields() below, for configs built in code (FieldCheck: "path.key: why (got v)");
//   - the commented example (satyrr::fields::example_yaml, satyrr/common/config_example.hpp).
// A walk visits the fields of a struct in table order, then its sections' fields and rules
// (each where the table names the section), then the struct's own rules.
//
// The visitor calls (`why` is a one-line reason, shown in the generated example):
//   number(key, double&, Range, why)
//   reciprocal(key, member_name, double&, Range, why)  the key is 1 / member (a rate in the
//       file, a period in the struct); Range is the key's; validate() checks the member
//       against its reciprocal under member_name
//   scaled(key, member_name, double&, member_per_key, Range, why)  the key in other units
//       (max_age_ms for max_age_s: member = key x member_per_key); Range is the key's
//   integer(key, integral&, min, max, why)
//   integers(key, std::vector<integral>&, min, max, why)  a list of any length
//   boolean(key, bool&, why)
//   string(key, std::string&, why, StringOpts)         non-empty, a path relative to the file
//   choice(key, enum&, const Named<enum> (&names)[N], why)  the words in the error's order
//   required(key, double&, Range, why)                 as number, but the key must be given
//   numbers(key, std::array<double, N>&, Range, why)    exactly N elements, each in Range (also
//       a fixed-size vector with SizeAtCompileTime and operator[], an Eigen::Vector3d)
//   section(key, struct&, why)                         a nested mapping with its own table
//   group(key, why, fn)    a nested mapping of members of this struct: fn(visitor) visits them
//       (validate() names them by their key path, "sim.ground.friction")
//   list(key, N, ListCount, why, fn)   a list of exactly N mappings: fn(visitor, i) visits the
//       members of element i (validate() names them "cells[2].axis"); another length is
//       refused at the key with ListCount's reason
//   list_up_to(key, int& count, max, ListCount, why, fn)   a list of 0 ... max mappings, their
//       number in `count`
// A rule on an element's key names it by its index: "cells[2].axis".
// Setup only: nothing here runs in a loop step.
#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "satyrr/common/field_check.hpp"
#include "satyrr/common/range.hpp"

namespace satyrr::fields {

// C is T or const T: one table serves the reader (T&) and validate() (const T&).
template <class C, class T>
concept Of = std::same_as<std::remove_const_t<C>, T>;

// One word of a choice key and the enum value it selects.
template <class E>
struct Named {
  const char* name;
  E value;
};

struct StringOpts {
  // Non-null: an empty value is refused with this reason.
  const char* non_empty_why = nullptr;
  // A relative path is taken relative to the config file's folder (by the YAML reader).
  bool path_relative_to_file = false;
};

// The reason a list of the wrong length is refused ("needs exactly 6 load cells"), with
// ", got <n>" appended when say_got.
struct ListCount {
  const char* why;
  bool say_got = false;
  std::string text(std::size_t got) const {
    return std::string(why) + (say_got ? ", got " + std::to_string(got) : "");
  }
};

// The element count of a list of numbers: std::array<double, N>, or a fixed-size vector type
// with SizeAtCompileTime (an Eigen vector: no Eigen header needed here).
template <class A>
struct FixedSize;
template <std::size_t N>
struct FixedSize<std::array<double, N>> {
  static constexpr std::size_t value = N;
};
template <class A>
requires requires { A::SizeAtCompileTime; }
struct FixedSize<A> {
  static_assert(A::SizeAtCompileTime > 0, "a fixed-size vector");
  static constexpr std::size_t value = static_cast<std::size_t>(A::SizeAtCompileTime);
};
template <class A>
inline constexpr std::size_t fixed_size_v = FixedSize<std::remove_const_t<A>>::value;

// Element i of such a list (an Eigen vector is indexed by a signed index).
template <class A>
decltype(auto) element(A& m, std::size_t i) {
  if constexpr (requires { std::remove_const_t<A>::SizeAtCompileTime; }) {
    return m[static_cast<std::ptrdiff_t>(i)];
  } else {
    return m[i];
  }
}

// The failure of a cross-field rule: `field` is the key's path below the struct
// ("recover_loss_percent", "height.min_height_m"), `what` the reason. The walk's fail throws.
class RuleCheck {
 public:
  using Fail = std::function<void(std::string_view field, const std::string& what)>;
  explicit RuleCheck(Fail fail) : fail_(std::move(fail)) {}
  void require(bool ok, std::string_view field, const std::string& what) const {
    if (!ok) fail_(field, what);
  }

 private:
  Fail fail_;
};

template <class C>
concept HasRules = requires(const C& c, const RuleCheck& r) {
  check_rules(c, r);
};

template <class C>
void run_rules(const C& c, const RuleCheck& r) {
  if constexpr (HasRules<C>) check_rules(c, r);
}

// The member range of a reciprocal key whose range is `key_range` (both ends > 0).
inline Range reciprocal_range(const Range& key_range) {
  return {1.0 / key_range.max, 1.0 / key_range.min, key_range.max_inclusive,
          key_range.min_inclusive};
}

// The member range of a scaled key (member = key x member_per_key, member_per_key > 0).
inline Range scaled_range(const Range& key_range, double member_per_key) {
  return {key_range.min * member_per_key, key_range.max * member_per_key, key_range.min_inclusive,
          key_range.max_inclusive};
}

template <class C>
void validate_fields(const C& c, const FieldCheck& f);

// The walk of validate(): every range of the table, the non-empty strings, then the rules.
class FieldValidator {
 public:
  explicit FieldValidator(const FieldCheck& f) : f_(f) {}

  void number(std::string_view key, double m, const Range& r, std::string_view) const {
    f_.range(key, m, r);
  }
  void reciprocal(std::string_view, std::string_view member, double m, const Range& r,
                  std::string_view) const {
    f_.range(member, m, reciprocal_range(r));
  }
  void scaled(std::string_view, std::string_view member, double m, double member_per_key,
              const Range& r, std::string_view) const {
    f_.range(member, m, scaled_range(r, member_per_key));
  }
  template <class T>
  void integer(std::string_view key, const T& m, std::int64_t min, std::int64_t max,
               std::string_view) const {
    if constexpr (std::is_unsigned_v<T>) {
      // Beyond int64: the reader's range without a value it could print.
      f_.require(m <= static_cast<std::uint64_t>(max), key,
                 "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    }
    f_.range(key, static_cast<std::int64_t>(m), min, max);
  }
  template <class T>
  void integers(std::string_view key, const std::vector<T>& m, std::int64_t min, std::int64_t max,
                std::string_view) const {
    for (std::size_t i = 0; i < m.size(); ++i) {
      f_.range(std::string(key) + "[" + std::to_string(i) + "]", static_cast<std::int64_t>(m[i]),
               min, max);
    }
  }
  void boolean(std::string_view, bool, std::string_view) const {}
  void string(std::string_view key, const std::string& m, std::string_view,
              StringOpts o = {}) const {
    if (o.non_empty_why != nullptr) f_.require(!m.empty(), key, o.non_empty_why);
  }
  // An enum member holds one of its values: nothing to check.
  template <class E, std::size_t N>
  void choice(std::string_view, const E&, const Named<E> (&)[N], std::string_view) const {}
  void required(std::string_view key, double m, const Range& r, std::string_view) const {
    f_.range(key, m, r);
  }
  template <class A>
  void numbers(std::string_view key, const A& m, const Range& r, std::string_view) const {
    for (std::size_t i = 0; i < fixed_size_v<A>; ++i) {
      f_.range(std::string(key) + "[" + std::to_string(i) + "]", element(m, i), r);
    }
  }
  template <class S>
  void section(std::string_view key, const S& m, std::string_view) const {
    validate_fields(m, f_.at(key));
  }
  template <class Fn>
  void group(std::string_view key, std::string_view, Fn&& fn) const {
    const FieldCheck g = f_.at(key);
    FieldValidator v(g);
    fn(v);
  }
  template <class Fn>
  void list(std::string_view key, std::size_t n, const ListCount&, std::string_view,
            Fn&& fn) const {
    elements(key, n, fn);
  }
  template <class Fn>
  void list_up_to(std::string_view key, const int& count, std::size_t max, const ListCount& c,
                  std::string_view, Fn&& fn) const {
    f_.require(count >= 0 && static_cast<std::size_t>(count) <= max, key, c.why);
    elements(key, static_cast<std::size_t>(count), fn);
  }

 private:
  template <class Fn>
  void elements(std::string_view key, std::size_t n, Fn& fn) const {
    for (std::size_t i = 0; i < n; ++i) {
      const FieldCheck e = f_.at(std::string(key) + "[" + std::to_string(i) + "]");
      FieldValidator v(e);
      fn(v, i);
    }
  }

  const FieldCheck& f_;
};

// Throws std::invalid_argument "<path>.<key>: <why> (got <value>)" for the first bad field.
template <class C>
void validate_fields(const C& c, const FieldCheck& f) {
  FieldValidator v(f);
  visit_fields(v, c);
  run_rules(
      c, RuleCheck([&f](std::string_view field, const std::string& what) { f.fail(field, what); }));
}

}  // namespace satyrr::fields
