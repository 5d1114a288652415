#include "satyrr/common/config_table_reader.hpp"

#include <filesystem>

namespace satyrr::config {

void fail_at(ConfigSection s, std::string_view field, const std::string& what) {
  const auto dot = field.find('.');
  if (dot == std::string_view::npos) s.fail(std::string(field), what);
  fail_at(s.section(std::string(field.substr(0, dot))), field.substr(dot + 1), what);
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
