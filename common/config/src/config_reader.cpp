#include "satyrr/common/config_reader.hpp"

#include <cctype>
#include <cmath>
#include <sstream>

#include "config_input_checks.hpp"

namespace satyrr::config {
namespace {

using detail::check_tree;
using detail::read_config_file;

std::string format_error(const std::string& file, int line, const std::string& key,
                         const std::string& what) {
  std::ostringstream os;
  os << file;
  if (line > 0) os << ':' << line;
  os << ": ";
  if (!key.empty()) os << key << ": ";
  os << what;
  return os.str();
}

constexpr const char* kEmptyValue =
    "empty value: give a value, or remove the key to use its default";

// Optional sign, then '0' followed by a digit: 010 is 10 to one reader and octal 8 to
// another (YAML 1.1, strtol base 0), so neither is guessed at.
bool has_leading_zero(const std::string& s) {
  const std::size_t at = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
  return s.size() > at + 1 && s[at] == '0' &&
         std::isdigit(static_cast<unsigned char>(s[at + 1])) != 0;
}

std::string leading_zero_message(const std::string& s) {
  return "leading zeros are not allowed (got '" + s +
         "'): a number with a leading 0 reads as octal in YAML 1.1 (010 = 8) and as decimal "
         "elsewhere (010 = 10); write it without the leading zeros";
}

std::string render(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

}  // namespace

ConfigError::ConfigError(std::string file, int line, std::string key, const std::string& what)
    : std::runtime_error(format_error(file, line, key, what)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)) {}

ConfigSection::ConfigSection(YAML::Node node, std::string file, std::string path, bool present)
    : node_(std::move(node)),
      file_(std::move(file)),
      path_(std::move(path)),
      present_(present),
      used_(std::make_shared<std::set<std::string>>()) {}

ConfigSection ConfigSection::load_string(const std::string& text, const std::string& name) {
  if (text.size() > kMaxConfigFileBytes) {
    throw ConfigError(name, 0, "",
                      "file is " + std::to_string(text.size()) + " bytes, over the limit of " +
                          std::to_string(kMaxConfigFileBytes) + " bytes (1 MiB) for a config file");
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(name, e.mark.is_null() ? 0 : e.mark.line + 1, "",
                      "YAML syntax error: " + e.msg);
  }
  if (!root || root.IsNull()) throw ConfigError(name, 0, "", "file is empty");
  if (!root.IsMap()) {
    throw ConfigError(name, root.Mark().line + 1, "",
                      "top level must be a mapping of keys, got " + render(root));
  }
  check_tree(root, name, "");
  return ConfigSection(root, name, "", true);
}

ConfigSection ConfigSection::load_file(const std::string& path) {
  return load_string(read_config_file(path), path);
}

ConfigSection ConfigSection::load_file(const std::string& path,
                                       const std::vector<std::string>& overrides) {
  ConfigSection root = load_file(path);
  for (const auto& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw ConfigError("--set " + o, 0, "", "an override must look like key.path=value");
    }
    const std::string key = o.substr(0, eq);
    YAML::Node value;
    try {
      value = YAML::Load(o.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw ConfigError("--set " + o, 0, key, "YAML syntax error: " + e.msg);
    }
    if (value.IsNull()) throw ConfigError("--set " + o, 0, key, kEmptyValue);
    check_tree(value, "--set " + o, key);
    // Walk (and create) the mappings along the dotted path.
    std::vector<YAML::Node> chain{root.node_};
    std::size_t start = 0;
    for (;;) {
      const auto dot = key.find('.', start);
      const std::string part =
          key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
      if (part.empty()) throw ConfigError("--set " + o, 0, key, "empty key in the path");
      YAML::Node parent = chain.back();
      if (!parent.IsMap() && !parent.IsNull()) {
        throw ConfigError("--set " + o, 0, key,
                          "'" + part + "' is under a value that is not a mapping");
      }
      if (dot == std::string::npos) {
        parent[part] = value;
        break;
      }
      YAML::Node child = parent[part];
      if (!child.IsDefined() || child.IsNull()) {
        parent[part] = YAML::Node(YAML::NodeType::Map);
        child = parent[part];
      }
      chain.push_back(child);
      start = dot + 1;
    }
  }
  return root;
}

std::string ConfigSection::full_key(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

int ConfigSection::line() const {
  if (!present_ || !node_) return 0;
  const auto m = node_.Mark();
  return m.is_null() ? 0 : m.line + 1;
}

int ConfigSection::line_of(const std::string& key) const {
  if (present_ && node_.IsMap()) {
    for (const auto& kv : node_) {
      if (kv.first.Scalar() == key) {
        const auto m = kv.first.Mark();
        if (!m.is_null()) return m.line + 1;
      }
    }
  }
  return line();
}

void ConfigSection::fail(const std::string& key, const std::string& what) const {
  throw ConfigError(file_, key.empty() ? line() : line_of(key), key.empty() ? path_ : full_key(key),
                    what);
}

bool ConfigSection::has(const std::string& key) const {
  if (!present_ || !node_.IsMap()) return false;
  const YAML::Node& cnode = node_;
  const YAML::Node n = cnode[key];
  if (!n.IsDefined()) return false;
  if (n.IsNull()) fail(key, kEmptyValue);
  return true;
}

std::optional<YAML::Node> ConfigSection::lookup(const std::string& key, bool value_needed) {
  used_->insert(key);
  if (!present_ || !node_.IsMap()) return std::nullopt;
  const YAML::Node& cnode = node_;
  YAML::Node n = cnode[key];
  if (!n.IsDefined()) return std::nullopt;
  if (n.IsNull()) {
    // `key:` with nothing after it (or ~, null): for a value that is a mistake, not the
    // default; a section may be empty (all its keys take their defaults).
    if (value_needed) fail(key, kEmptyValue);
    return std::nullopt;
  }
  return n;
}

ConfigSection ConfigSection::section(const std::string& key) {
  const auto found = lookup(key, false);
  if (!found) return ConfigSection(YAML::Node(YAML::NodeType::Map), file_, full_key(key), false);
  const YAML::Node& n = *found;
  if (!n.IsMap()) fail(key, "must be a mapping of keys, got " + render(n));
  return ConfigSection(n, file_, full_key(key), true);
}

double ConfigSection::to_double(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) fail(key, "must be a number, got " + render(n));
  const std::string& s = n.Scalar();
  // YAML spells non-finite numbers .nan / .inf; accept them only to reject them clearly.
  double v = 0.0;
  if (s == ".nan" || s == ".NaN" || s == ".NAN" || s == "nan" || s == "NaN") {
    fail(key, "must be a finite number, got NaN");
  }
  if (s == ".inf" || s == "+.inf" || s == "-.inf" || s == ".Inf" || s == "-.Inf" || s == "inf" ||
      s == "-inf") {
    fail(key, "must be a finite number, got " + s);
  }
  if (has_leading_zero(s)) fail(key, leading_zero_message(s));
  std::size_t pos = 0;
  try {
    v = std::stod(s, &pos);
  } catch (const std::exception&) {
    fail(key, "must be a number, got '" + s + "'");
  }
  if (pos != s.size()) fail(key, "must be a number, got '" + s + "'");
  if (!std::isfinite(v)) fail(key, "must be a finite number, got '" + s + "'");
  return v;
}

std::int64_t ConfigSection::to_integer(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) fail(key, "must be an integer, got " + render(n));
  const std::string& s = n.Scalar();
  if (has_leading_zero(s)) fail(key, leading_zero_message(s));
  std::size_t pos = 0;
  long long v = 0;
  try {
    v = std::stoll(s, &pos, 0);  // decimal, or 0x.. hexadecimal
  } catch (const std::exception&) {
    fail(key, "must be an integer, got '" + s + "'");
  }
  if (pos != s.size()) fail(key, "must be an integer, got '" + s + "'");
  return v;
}

void ConfigSection::check_range(const std::string& key, double v, const Range& range) const {
  if (!range.contains(v)) {
    std::ostringstream os;
    os << range.describe() << " (got " << v << ")";
    fail(key, os.str());
  }
}

double ConfigSection::number(const std::string& key, double default_value, Range range) {
  const auto found = lookup(key);
  if (!found) return default_value;
  const YAML::Node& n = *found;
  const double v = to_double(n, key);
  check_range(key, v, range);
  return v;
}

double ConfigSection::required_number(const std::string& key, Range range) {
  const auto found = lookup(key);
  if (!found) fail(key, "is required");
  const YAML::Node& n = *found;
  const double v = to_double(n, key);
  check_range(key, v, range);
  return v;
}

std::int64_t ConfigSection::integer(const std::string& key, std::int64_t default_value,
                                    std::int64_t min, std::int64_t max) {
  const auto found = lookup(key);
  if (!found) return default_value;
  const YAML::Node& n = *found;
  const std::int64_t v = to_integer(n, key);
  if (v < min || v > max) {
    fail(key, "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "] (got " +
                  std::to_string(v) + ")");
  }
  return v;
}

bool ConfigSection::boolean(const std::string& key, bool default_value) {
  const auto found = lookup(key);
  if (!found) return default_value;
  const YAML::Node& n = *found;
  if (!n.IsScalar()) fail(key, "must be true or false, got " + render(n));
  const std::string& s = n.Scalar();
  if (s == "true" || s == "True" || s == "TRUE" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "False" || s == "FALSE" || s == "no" || s == "off") return false;
  fail(key, "must be true or false, got '" + s + "'");
}

std::string ConfigSection::string(const std::string& key, const std::string& default_value) {
  const auto found = lookup(key);
  if (!found) return default_value;
  const YAML::Node& n = *found;
  if (!n.IsScalar()) fail(key, "must be a string, got " + render(n));
  return n.Scalar();
}

std::string ConfigSection::choice(const std::string& key, const std::string& default_value,
                                  const std::vector<std::string>& choices) {
  const std::string v = string(key, default_value);
  for (const auto& c : choices) {
    if (c == v) return v;
  }
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  fail(key, "must be one of {" + list + "}, got '" + v + "'");
}

std::vector<double> ConfigSection::numbers(const std::string& key,
                                           const std::vector<double>& default_value,
                                           std::size_t expected_size, Range range) {
  const auto found = lookup(key);
  if (!found) return default_value;
  const YAML::Node& n = *found;
  if (!n.IsSequence()) fail(key, "must be a list of numbers, got " + render(n));
  if (expected_size != 0 && n.size() != expected_size) {
    fail(key, "must have " + std::to_string(expected_size) + " elements (got " +
                  std::to_string(n.size()) + ")");
  }
  std::vector<double> out;
  out.reserve(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    const double v = to_double(n[i], k);
    check_range(k, v, range);
    out.push_back(v);
  }
  return out;
}

std::vector<std::int64_t> ConfigSection::integers(const std::string& key,
                                                  const std::vector<std::int64_t>& default_value,
                                                  std::int64_t min, std::int64_t max) {
  const auto found = lookup(key);
  if (!found) return default_value;
  const YAML::Node& n = *found;
  if (!n.IsSequence()) fail(key, "must be a list of integers, got " + render(n));
  std::vector<std::int64_t> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    const std::int64_t v = to_integer(n[i], k);
    if (v < min || v > max) {
      fail(k, "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    }
    out.push_back(v);
  }
  return out;
}

std::vector<std::string> ConfigSection::strings(const std::string& key,
                                                const std::vector<std::string>& default_value) {
  const auto found = lookup(key);
  if (!found) return default_value;
  const YAML::Node& n = *found;
  if (!n.IsSequence()) fail(key, "must be a list of strings, got " + render(n));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) fail(key + "[" + std::to_string(i) + "]", "must be a string");
    out.push_back(n[i].Scalar());
  }
  return out;
}

std::vector<ConfigSection> ConfigSection::sections(const std::string& key) {
  const auto found = lookup(key, false);
  std::vector<ConfigSection> out;
  if (!found) return out;
  const YAML::Node& n = *found;
  if (!n.IsSequence()) fail(key, "must be a list, got " + render(n));
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string k = full_key(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) {
      throw ConfigError(file_, n[i].Mark().line + 1, k, "must be a mapping of keys");
    }
    out.push_back(ConfigSection(n[i], file_, k, true));
  }
  return out;
}

void ConfigSection::finish() const {
  if (!present_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (used_->count(key) == 0) {
      const auto m = kv.first.Mark();
      throw ConfigError(file_, m.is_null() ? line() : m.line + 1, full_key(key), "unknown key");
    }
  }
}

}  // namespace satyrr::config
