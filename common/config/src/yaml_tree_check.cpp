// The checks of a parsed YAML tree before any key is read: duplicate keys, non-scalar keys,
// depth and size.
#include <map>

#include "config_input_checks.hpp"
#include "satyrr/common/config_reader.hpp"

namespace satyrr::config::detail {
namespace {

// yaml-cpp keeps every pair of a mapping with a repeated key but finds only the first, so a
// repeated key would silently lose its second value: refuse it, at the second one's line.
// The walk is bounded in depth and in nodes visited (aliases can make a small file a huge
// tree).
constexpr int kMaxDepth = 64;
constexpr std::size_t kMaxNodesVisited = 1'000'000;

void check_tree(const YAML::Node& n, const std::string& file, const std::string& path, int depth,
                std::size_t& visited) {
  if (++visited > kMaxNodesVisited) {
    throw ConfigError(
        file, n.Mark().is_null() ? 0 : n.Mark().line + 1, path,
        "more than " + std::to_string(kMaxNodesVisited) + " values (aliases?); refused");
  }
  if (depth > kMaxDepth) {
    throw ConfigError(file, n.Mark().is_null() ? 0 : n.Mark().line + 1, path,
                      "nested deeper than " + std::to_string(kMaxDepth) + " levels; refused");
  }
  if (n.IsMap()) {
    std::map<std::string, int> first_line;
    for (const auto& kv : n) {
      const int line = kv.first.Mark().is_null() ? 0 : kv.first.Mark().line + 1;
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
      const std::string full = path.empty() ? key : path + "." + key;
      if (!kv.first.IsScalar())
        throw ConfigError(file, line, full, "a key must be a plain word, not a list or mapping");
      const auto [it, inserted] = first_line.emplace(key, line);
      if (!inserted) {
        throw ConfigError(file, line, full,
                          "duplicate key (first given at line " + std::to_string(it->second) +
                              "); each key may appear once");
      }
      check_tree(kv.second, file, full, depth + 1, visited);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      check_tree(n[i], file, path + "[" + std::to_string(i) + "]", depth + 1, visited);
    }
  }
}

}  // namespace

void check_tree(const YAML::Node& root, const std::string& file, const std::string& path) {
  std::size_t visited = 0;
  check_tree(root, file, path, 0, visited);
}

}  // namespace satyrr::config::detail
