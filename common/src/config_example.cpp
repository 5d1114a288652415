#include "satyrr/common/config_example.hpp"

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <system_error>

namespace satyrr::fields {

std::string format_scaled(double v) {
  std::array<char, 64> buf{};
  std::snprintf(buf.data(), buf.size(), "%.15g", v);
  return format_number(std::strtod(buf.data(), nullptr));
}

std::string format_reciprocal(double v) { return format_scaled(1.0 / v); }

std::string format_number(double v) {
  std::array<char, 64> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  std::string s(buf.data(), res.ptr);
  // A YAML reader takes "1e-05" as a string in YAML 1.1 without a dot: write "1.0e-05".
  const auto e = s.find('e');
  if (e != std::string::npos && s.find('.') == std::string::npos) s.insert(e, ".0");
  return s;
}

void ExampleWriter::comment(std::string_view why, const std::string& what) {
  if (why.empty() && what.empty()) return;
  std::string text(why);
  if (!what.empty()) text += text.empty() ? what : " (" + what + ")";
  // Wrapped at word boundaries to kExampleColumns.
  const std::string lead = std::string(static_cast<std::size_t>(indent_), ' ') + "#";
  std::string line = lead;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find(' ', at);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(at, end - at);
    if (line.size() > lead.size() && line.size() + 1 + word.size() > kExampleColumns) {
      out_ += line + "\n";
      line = lead;
    }
    line += " " + word;
    at = end + 1;
  }
  out_ += line + "\n";
}

void ExampleWriter::entry(std::string_view key, const std::string& value, std::string_view why,
                          const std::string& what) {
  comment(why, what);
  out_ +=
      std::string(static_cast<std::size_t>(indent_), ' ') + std::string(key) + ": " + value + "\n";
}

std::string ExampleWriter::quoted(const std::string& s) {
  std::string q = "'";
  for (const char ch : s) q += ch == '\'' ? std::string("''") : std::string(1, ch);
  return q + "'";
}

}  // namespace satyrr::fields
