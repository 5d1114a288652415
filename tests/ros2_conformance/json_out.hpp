#pragma once
// A minimal JSON writer for ros2_wire_decode_test (the generated wire_json.hpp): values as the
// Node side compares them exactly. 64-bit integers are decimal strings (JavaScript numbers
// hold 53 bits; Foxglove decodes them as BigInt); doubles are written with 17 significant
// digits (they parse back to the same double, -0 included), NaN and infinities as the
// strings "NaN", "Infinity", "-Infinity".
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace satyrr::ros2_conformance {

class JsonOut {
 public:
  void begin_object() { open('{'); }
  void end_object() { close('}'); }
  void begin_array() { open('['); }
  void end_array() { close(']'); }
  void key(const char* k) {
    comma();
    s_ += '"';
    s_ += k;
    s_ += "\":";
    after_key_ = true;
  }
  void raw(const std::string& v) {
    comma();
    s_ += v;
  }
  const std::string& str() const { return s_; }

 private:
  void open(char c) {
    comma();
    s_ += c;
    first_.push_back(true);
  }
  void close(char c) {
    s_ += c;
    first_.pop_back();
  }
  void comma() {
    if (after_key_) {
      after_key_ = false;
      return;
    }
    if (!first_.empty()) {
      if (!first_.back()) s_ += ',';
      first_.back() = false;
    }
  }
  std::string s_;
  std::vector<bool> first_;
  bool after_key_ = false;
};

inline void write(JsonOut& j, bool v) { j.raw(v ? "true" : "false"); }
inline void write(JsonOut& j, std::uint8_t v) { j.raw(std::to_string(v)); }
inline void write(JsonOut& j, std::int8_t v) { j.raw(std::to_string(v)); }
inline void write(JsonOut& j, std::uint16_t v) { j.raw(std::to_string(v)); }
inline void write(JsonOut& j, std::int16_t v) { j.raw(std::to_string(v)); }
inline void write(JsonOut& j, std::uint32_t v) { j.raw(std::to_string(v)); }
inline void write(JsonOut& j, std::int32_t v) { j.raw(std::to_string(v)); }
inline void write(JsonOut& j, std::uint64_t v) { j.raw('"' + std::to_string(v) + '"'); }
inline void write(JsonOut& j, std::int64_t v) { j.raw('"' + std::to_string(v) + '"'); }
inline void write(JsonOut& j, double v) {
  if (std::isnan(v)) {
    j.raw("\"NaN\"");
  } else if (std::isinf(v)) {
    j.raw(v > 0 ? "\"Infinity\"" : "\"-Infinity\"");
  } else {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    j.raw(buf);
  }
}
inline void write(JsonOut& j, float v) { write(j, static_cast<double>(v)); }

}  // namespace satyrr::ros2_conformance
