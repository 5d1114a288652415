#include "satyrr/recorder/cdr_decoder.hpp"

#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace satyrr::recorder {

namespace {

const IdlStruct& struct_of(const IdlSchema& schema, const std::string& type) {
  const IdlStruct* s = schema.find_struct(type);
  if (s == nullptr)
    throw std::invalid_argument("unknown type '" + type + "' (not in the stored definition)");
  return *s;
}

std::size_t element_count(const IdlField& f) {
  std::size_t n = 1;
  for (const auto d : f.dims) n *= d;
  return n;
}

std::string index_suffix(const IdlField& f, std::size_t flat) {
  std::string s;
  std::vector<std::size_t> idx(f.dims.size());
  for (std::size_t k = f.dims.size(); k-- > 0;) {
    idx[k] = flat % f.dims[k];
    flat /= f.dims[k];
  }
  for (const auto i : idx) s.append("[").append(std::to_string(i)).append("]");
  return s;
}

void columns_of(const IdlSchema& schema, const IdlStruct& s, const std::string& prefix,
                std::vector<std::string>& out) {
  for (const auto& f : s.fields) {
    const std::size_t n = element_count(f);
    for (std::size_t e = 0; e < n; ++e) {
      const std::string name =
          prefix + f.name + (f.dims.empty() ? std::string() : index_suffix(f, e));
      if (f.kind == IdlKind::structure) {
        columns_of(schema, struct_of(schema, f.type_name), name + ".", out);
      } else {
        out.push_back(name);
      }
    }
  }
}

struct Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Reader {
 public:
  Reader(const std::uint8_t* d, std::size_t n, bool big_endian)
      : d_(d), n_(n), pos_(4), swap_(big_endian) {}
  // XCDR1: a primitive is aligned to its size, counted from the end of the encapsulation header.
  void align(std::size_t a) {
    const std::size_t rel = pos_ - 4;
    pos_ += (a - rel % a) % a;
  }
  template <typename T>
  T read() {
    align(sizeof(T));
    if (pos_ + sizeof(T) > n_)
      throw Failure(std::string("sample too short at byte ").append(std::to_string(pos_)));
    std::uint8_t b[sizeof(T)];
    std::memcpy(b, d_ + pos_, sizeof(T));
    if (swap_) {
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    }
    T v;
    std::memcpy(&v, b, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string read_string(std::size_t bound) {
    const auto len = read<std::uint32_t>();  // including the terminating NUL
    if (len == 0 || pos_ + len > n_)
      throw Failure(std::string("bad string length ").append(std::to_string(len)));
    if (bound != 0 && len - 1 > bound)
      throw Failure(std::string("string longer than its bound ").append(std::to_string(bound)));
    std::string s(reinterpret_cast<const char*>(d_ + pos_), len - 1);
    pos_ += len;
    return s;
  }
  std::size_t pos() const { return pos_; }

 private:
  const std::uint8_t* d_;
  std::size_t n_;
  std::size_t pos_;
  bool swap_;
};

std::string csv_quoted(const std::string& s) {
  bool plain = true;
  for (const char c : s) {
    if (c == ',' || c == '"' || c == '\n' || c == '\r') plain = false;
  }
  if (plain) return s;
  std::string q = "\"";
  for (const char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

std::string fmt_double(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

void decode_struct(const IdlSchema& schema, const IdlStruct& s, Reader& r,
                   std::vector<std::string>& out) {
  for (const auto& f : s.fields) {
    const std::size_t n = element_count(f);
    for (std::size_t e = 0; e < n; ++e) {
      switch (f.kind) {
        case IdlKind::boolean:
          out.push_back(r.read<std::uint8_t>() != 0 ? "1" : "0");
          break;
        case IdlKind::octet:
        case IdlKind::uint8:
          out.push_back(std::to_string(r.read<std::uint8_t>()));
          break;
        case IdlKind::int8:
          out.push_back(std::to_string(r.read<std::int8_t>()));
          break;
        case IdlKind::int16:
          out.push_back(std::to_string(r.read<std::int16_t>()));
          break;
        case IdlKind::uint16:
          out.push_back(std::to_string(r.read<std::uint16_t>()));
          break;
        case IdlKind::int32:
          out.push_back(std::to_string(r.read<std::int32_t>()));
          break;
        case IdlKind::uint32:
        case IdlKind::enumeration:
          out.push_back(std::to_string(r.read<std::uint32_t>()));
          break;
        case IdlKind::int64:
          out.push_back(std::to_string(r.read<std::int64_t>()));
          break;
        case IdlKind::uint64:
          out.push_back(std::to_string(r.read<std::uint64_t>()));
          break;
        case IdlKind::float32:
          out.push_back(fmt_double(static_cast<double>(r.read<float>())));
          break;
        case IdlKind::float64:
          out.push_back(fmt_double(r.read<double>()));
          break;
        case IdlKind::string:
          out.push_back(csv_quoted(r.read_string(f.string_bound)));
          break;
        case IdlKind::structure:
          decode_struct(schema, struct_of(schema, f.type_name), r, out);
          break;
      }
    }
  }
}

}  // namespace

std::vector<std::string> cdr_columns(const IdlSchema& schema, const std::string& type) {
  std::vector<std::string> out;
  columns_of(schema, struct_of(schema, type), "", out);
  return out;
}

CdrDecodeResult decode_cdr(const IdlSchema& schema, const std::string& type,
                           const std::uint8_t* data, std::size_t size,
                           std::vector<std::string>& values) {
  CdrDecodeResult res;
  values.clear();
  if (size < 4) {
    res.error = "sample shorter than its encapsulation header";
    return res;
  }
  // Encapsulation (RTPS 10.5): 0x0000 CDR_BE, 0x0001 CDR_LE (plain CDR, what @final writes).
  if (data[0] != 0 || data[1] > 1) {
    res.error = "encapsulation " + std::to_string(data[0]) + "," + std::to_string(data[1]) +
                " is not plain CDR";
    return res;
  }
  try {
    Reader r(data, size, data[1] == 0);
    decode_struct(schema, struct_of(schema, type), r, values);
    res.consumed = r.pos();
    res.ok = true;
  } catch (const std::exception& e) {
    res.error = e.what();
  }
  return res;
}

}  // namespace satyrr::recorder
