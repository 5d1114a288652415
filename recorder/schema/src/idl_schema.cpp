#include "satyrr/recorder/idl_schema.hpp"

#include <cctype>
#include <cstdlib>

namespace satyrr::recorder {

IdlParseError::IdlParseError(int l, const std::string& what)
    : std::runtime_error("line " + std::to_string(l) + ": " + what), line(l) {}

namespace {

struct Token {
  std::string text;
  int line = 1;
};

// Identifiers (with ::), numbers, single punctuation; comments and preprocessor lines dropped.
std::vector<Token> tokenize(const std::string& s) {
  std::vector<Token> out;
  int line = 1;
  std::size_t i = 0;
  bool line_start = true;
  while (i < s.size()) {
    const char c = s[i];
    if (c == '\n') {
      ++line;
      ++i;
      line_start = true;
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    if (line_start && c == '#') {  // #include, #pragma: the definitions are all in the text
      while (i < s.size() && s[i] != '\n') ++i;
      continue;
    }
    line_start = false;
    if (c == '/' && i + 1 < s.size() && s[i + 1] == '/') {
      while (i < s.size() && s[i] != '\n') ++i;
      continue;
    }
    if (c == '/' && i + 1 < s.size() && s[i + 1] == '*') {
      i += 2;
      while (i + 1 < s.size() && !(s[i] == '*' && s[i + 1] == '/')) {
        if (s[i] == '\n') ++line;
        ++i;
      }
      i += 2;
      continue;
    }
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
      std::size_t j = i;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_' ||
                              (s[j] == ':' && j + 1 < s.size() && s[j + 1] == ':'))) {
        j += (s[j] == ':') ? 2 : 1;
      }
      out.push_back({s.substr(i, j - i), line});
      i = j;
      continue;
    }
    if (c == ':' && i + 1 < s.size() && s[i + 1] == ':') {  // a leading "::" of a scoped name
      i += 2;
      continue;
    }
    out.push_back({std::string(1, c), line});
    ++i;
  }
  return out;
}

class Parser {
 public:
  Parser(std::vector<Token> t, std::map<std::string, IdlStruct>& structs,
         std::map<std::string, IdlEnum>& enums)
      : t_(std::move(t)), structs_(structs), enums_(enums) {}

  void definitions(bool in_module) {
    while (pos_ < t_.size()) {
      if (peek() == "}") {
        if (!in_module) fail("unexpected '}'");
        return;
      }
      skip_annotations();
      const std::string kw = next();
      if (kw == "module") {
        const std::string name = next();
        expect("{");
        scope_.push_back(name);
        definitions(true);
        expect("}");
        expect(";");
        scope_.pop_back();
      } else if (kw == "struct") {
        parse_struct();
      } else if (kw == "enum") {
        parse_enum();
      } else if (kw == "const") {
        while (next() != ";") {
        }
      } else {
        fail("unsupported definition '" + kw + "'");
      }
    }
    if (in_module) fail("missing '}' of a module");
  }

 private:
  const std::string& peek() const {
    static const std::string end;
    return pos_ < t_.size() ? t_[pos_].text : end;
  }
  int line() const { return t_.empty() ? 1 : t_[pos_ < t_.size() ? pos_ : t_.size() - 1].line; }
  [[noreturn]] void fail(const std::string& what) const { throw IdlParseError(line(), what); }
  std::string next() {
    if (pos_ >= t_.size()) fail("unexpected end of the definition");
    return t_[pos_++].text;
  }
  void expect(const std::string& s) {
    const std::string got = next();
    if (got != s) {
      --pos_;
      fail("expected '" + s + "', got '" + got + "'");
    }
  }
  void skip_annotations() {
    while (peek() == "@") {
      ++pos_;
      next();
      if (peek() == "(") {
        int depth = 0;
        do {
          const std::string s = next();
          if (s == "(") ++depth;
          if (s == ")") --depth;
        } while (depth > 0);
      }
    }
  }
  std::string scoped(const std::string& name) const {
    std::string s;
    for (const auto& m : scope_) s += m + "::";
    return s + name;
  }
  std::size_t number() {
    const std::string s = next();
    char* end = nullptr;
    const unsigned long long v = std::strtoull(s.c_str(), &end, 0);
    if (end == s.c_str() || *end != '\0') fail("expected a number, got '" + s + "'");
    return static_cast<std::size_t>(v);
  }
  // A type name used inside the current scope: the innermost scope that defines it.
  bool resolve(const std::string& name, IdlField& f) const {
    for (std::size_t n = scope_.size() + 1; n-- > 0;) {
      std::string s;
      for (std::size_t i = 0; i < n; ++i) s += scope_[i] + "::";
      s += name;
      if (structs_.count(s)) {
        f.kind = IdlKind::structure;
        f.type_name = s;
        return true;
      }
      if (enums_.count(s)) {
        f.kind = IdlKind::enumeration;
        f.type_name = s;
        return true;
      }
    }
    return false;
  }
  void type_spec(IdlField& f) {
    static const std::map<std::string, IdlKind> prims = {
        {"boolean", IdlKind::boolean}, {"octet", IdlKind::octet},   {"char", IdlKind::int8},
        {"int8", IdlKind::int8},       {"uint8", IdlKind::uint8},   {"int16", IdlKind::int16},
        {"short", IdlKind::int16},     {"uint16", IdlKind::uint16}, {"int32", IdlKind::int32},
        {"long", IdlKind::int32},      {"uint32", IdlKind::uint32}, {"int64", IdlKind::int64},
        {"uint64", IdlKind::uint64},   {"float", IdlKind::float32}, {"double", IdlKind::float64}};
    std::string t = next();
    if (t == "unsigned") {
      const std::string u = next();
      if (u == "short") {
        f.kind = IdlKind::uint16;
      } else if (u == "long" && peek() == "long") {
        ++pos_;
        f.kind = IdlKind::uint64;
      } else if (u == "long") {
        f.kind = IdlKind::uint32;
      } else {
        fail("unsupported type 'unsigned " + u + "'");
      }
      return;
    }
    if (t == "long" && peek() == "long") {
      ++pos_;
      f.kind = IdlKind::int64;
      return;
    }
    if (t == "string") {
      f.kind = IdlKind::string;
      if (peek() == "<") {
        ++pos_;
        f.string_bound = number();
        expect(">");
      }
      return;
    }
    if (t == "sequence" || t == "wstring" || t == "map") fail("unsupported type '" + t + "'");
    const auto p = prims.find(t);
    if (p != prims.end()) {
      f.kind = p->second;
      return;
    }
    if (!resolve(t, f)) fail("unknown type '" + t + "'");
  }
  void parse_struct() {
    IdlStruct s;
    s.name = scoped(next());
    if (peek() == ";") {  // forward declaration
      ++pos_;
      return;
    }
    expect("{");
    while (peek() != "}") {
      skip_annotations();
      IdlField base;
      type_spec(base);
      while (true) {
        IdlField f = base;
        f.name = next();
        while (peek() == "[") {
          ++pos_;
          f.dims.push_back(number());
          expect("]");
        }
        s.fields.push_back(f);
        if (peek() == ",") {
          ++pos_;
          continue;
        }
        expect(";");
        break;
      }
    }
    expect("}");
    expect(";");
    structs_[s.name] = std::move(s);
  }
  void parse_enum() {
    IdlEnum e;
    e.name = scoped(next());
    expect("{");
    while (peek() != "}") {
      skip_annotations();
      e.values.push_back(next());
      if (peek() == ",") ++pos_;
    }
    expect("}");
    expect(";");
    enums_[e.name] = std::move(e);
  }

  std::vector<Token> t_;
  std::size_t pos_ = 0;
  std::vector<std::string> scope_;
  std::map<std::string, IdlStruct>& structs_;
  std::map<std::string, IdlEnum>& enums_;
};

}  // namespace

void IdlSchema::add(const std::string& text) {
  Parser p(tokenize(text), structs_, enums_);
  p.definitions(false);
}

void IdlSchema::add_ros2idl(const std::string& text) {
  std::vector<std::string> parts(1);
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    if (line.rfind("IDL: ", 0) == 0) {
      parts.emplace_back();
      parts.back() += "\n";  // keeps line numbers of a part meaningful within the text
    } else if (line.size() >= 80 && line.find_first_not_of('=') == std::string::npos) {
      parts.back() += "\n";
    } else {
      parts.back() += line + "\n";
    }
    start = end + 1;
  }
  // A part may use a type of a later part: retry the failed ones while any succeeds.
  std::vector<std::string> pending = parts;
  while (!pending.empty()) {
    std::vector<std::string> failed;
    IdlParseError last(0, "");
    for (const auto& p : pending) {
      try {
        add(p);
      } catch (const IdlParseError& e) {
        failed.push_back(p);
        last = e;
      }
    }
    if (failed.size() == pending.size()) throw last;
    pending = std::move(failed);
  }
}

const IdlStruct* IdlSchema::find_struct(const std::string& name) const {
  const auto it =
      structs_.find(name.find('/') != std::string::npos ? scoped_from_resource(name) : name);
  return it == structs_.end() ? nullptr : &it->second;
}

const IdlEnum* IdlSchema::find_enum(const std::string& name) const {
  const auto it =
      enums_.find(name.find('/') != std::string::npos ? scoped_from_resource(name) : name);
  return it == enums_.end() ? nullptr : &it->second;
}

std::string scoped_from_resource(const std::string& resource) {
  std::string s;
  for (const char c : resource) {
    if (c == '/') {
      s += "::";
    } else {
      s += c;
    }
  }
  return s;
}

std::string resource_from_scoped(const std::string& scoped) {
  std::string s;
  for (std::size_t i = 0; i < scoped.size(); ++i) {
    if (scoped[i] == ':' && i + 1 < scoped.size() && scoped[i + 1] == ':') {
      s += '/';
      ++i;
    } else {
      s += scoped[i];
    }
  }
  return s;
}

}  // namespace satyrr::recorder
