#include "satyrr/common/config_table_reader.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace satyrr::config {

void fail_at(ConfigSection s, std::string_view field, const std::string& what) {
  const auto dot = field.find('.');
  if (dot == std::string_view::npos) s.fail(std::string(field), what);
  const std::string head(field.substr(0, dot));
  const auto open = head.find('[');
  if (open != std::string::npos && head.back() == ']') {
    // An element of a list: "cells[2]".
    const std::size_t i = std::stoul(head.substr(open + 1, head.size() - open - 2));
    std::vector<ConfigSection> elements = s.sections(head.substr(0, open));
    if (i < elements.size()) fail_at(elements[i], field.substr(dot + 1), what);
  }
  fail_at(s.section(head), field.substr(dot + 1), what);
}

std::string resolve_relative_to_file(const std::string& path, const std::string& file) {
  std::filesystem::path p(path);
  if (p.is_relative()) {
    const auto dir = std::filesystem::path(file).parent_path();
    if (!dir.empty()) p = dir / p;
  }
  return p.string();
}

}  // namespace satyrr::config
