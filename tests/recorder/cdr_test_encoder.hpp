#pragma once
// Test helper: encodes a sample of any IDL struct as plain CDR (XCDR1, little endian) with a
// distinct, deterministic value in every leaf field, and returns the text each field must
// export as. Walks the same IdlSchema the decoder uses, so together with the generated
// types' own (de)serialisation it checks every field of every type, whatever the IDL adds.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "satyrr/recorder/idl_schema.hpp"

namespace satyrr::recorder::testing {

class CdrTestEncoder {
 public:
  explicit CdrTestEncoder(const IdlSchema& s) : schema_(s) {}

  // bytes: the payload with its CDR_LE encapsulation header; expected: one text per column.
  void encode(const std::string& type, std::vector<std::uint8_t>& bytes,
              std::vector<std::string>& expected) {
    bytes_ = {0x00, 0x01, 0x00, 0x00};
    expected_.clear();
    k_ = 0;
    encode_struct(*schema_.find_struct(type));
    bytes = bytes_;
    expected = expected_;
  }

 private:
  void align(std::size_t a) {
    while ((bytes_.size() - 4) % a != 0) bytes_.push_back(0);
  }
  template <typename T>
  void put(T v, const std::string& text) {
    align(sizeof(T));
    std::uint8_t b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    bytes_.insert(bytes_.end(), b, b + sizeof(T));
    expected_.push_back(text);
  }
  void encode_struct(const IdlStruct& s) {
    for (const auto& f : s.fields) {
      std::size_t n = 1;
      for (const auto d : f.dims) n *= d;
      for (std::size_t e = 0; e < n; ++e) leaf(f);
    }
  }
  void leaf(const IdlField& f) {
    const std::uint64_t k = ++k_;
    char d[40];
    switch (f.kind) {
      case IdlKind::boolean:
        put<std::uint8_t>(k % 2, std::to_string(k % 2));
        break;
      case IdlKind::octet:
      case IdlKind::uint8:
        put<std::uint8_t>(static_cast<std::uint8_t>(k),
                          std::to_string(static_cast<std::uint8_t>(k)));
        break;
      case IdlKind::int8:
        put<std::int8_t>(static_cast<std::int8_t>(-static_cast<int>(k % 100)),
                         std::to_string(-static_cast<int>(k % 100)));
        break;
      case IdlKind::int16:
        put<std::int16_t>(static_cast<std::int16_t>(-static_cast<int>(k)),
                          std::to_string(-static_cast<int>(k)));
        break;
      case IdlKind::uint16:
        put<std::uint16_t>(static_cast<std::uint16_t>(k), std::to_string(k));
        break;
      case IdlKind::int32:
        put<std::int32_t>(-static_cast<std::int32_t>(k) * 1000,
                          std::to_string(-static_cast<std::int32_t>(k) * 1000));
        break;
      case IdlKind::uint32:
        put<std::uint32_t>(static_cast<std::uint32_t>(k) * 100000u, std::to_string(k * 100000u));
        break;
      case IdlKind::enumeration: {
        const auto m =
            static_cast<std::uint32_t>(k % schema_.find_enum(f.type_name)->values.size());
        put<std::uint32_t>(m, std::to_string(m));
        break;
      }
      case IdlKind::int64:
        put<std::int64_t>(-static_cast<std::int64_t>(k) * 1'000'000'007LL,
                          std::to_string(-static_cast<std::int64_t>(k) * 1'000'000'007LL));
        break;
      case IdlKind::uint64:
        put<std::uint64_t>(k * 0x0123456789ULL, std::to_string(k * 0x0123456789ULL));
        break;
      case IdlKind::float32: {
        const float v = static_cast<float>(k) + 0.25f;
        std::snprintf(d, sizeof d, "%.17g", static_cast<double>(v));
        put<float>(v, d);
        break;
      }
      case IdlKind::float64: {
        const double v = static_cast<double>(k) / 3.0 - 7.0;
        std::snprintf(d, sizeof d, "%.17g", v);
        put<double>(v, d);
        break;
      }
      case IdlKind::string: {
        std::string s = "s" + std::to_string(k);
        if (f.string_bound != 0 && s.size() > f.string_bound) s.resize(f.string_bound);
        align(4);
        const auto len = static_cast<std::uint32_t>(s.size() + 1);
        std::uint8_t b[4];
        std::memcpy(b, &len, 4);
        bytes_.insert(bytes_.end(), b, b + 4);
        bytes_.insert(bytes_.end(), s.begin(), s.end());
        bytes_.push_back(0);
        expected_.push_back(s);
        break;
      }
      case IdlKind::structure:
        --k_;
        encode_struct(*schema_.find_struct(f.type_name));
        break;
    }
  }

  const IdlSchema& schema_;
  std::vector<std::uint8_t> bytes_;
  std::vector<std::string> expected_;
  std::uint64_t k_ = 0;
};

}  // namespace satyrr::recorder::testing
