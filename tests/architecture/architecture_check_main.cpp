// satyrr_architecture_check --graph FILE [--core T]... [--forbid-link T]... [--forbid-include P]...
//                           [--separate FROM_DIR TO_DIR]...
// Prints one line per violation; exit 0 when there is none, 1 when there are, 2 on bad input.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "architecture_check.hpp"

int main(int argc, char** argv) {
  namespace arch = satyrr::architecture;
  std::string graph_file;
  arch::CoreRules rules;
  std::vector<std::pair<std::string, std::string>> separations;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has1 = i + 1 < argc;
    if (a == "--graph" && has1) {
      graph_file = argv[++i];
    } else if (a == "--core" && has1) {
      rules.cores.emplace_back(argv[++i]);
    } else if (a == "--forbid-link" && has1) {
      rules.forbidden_links.emplace_back(argv[++i]);
    } else if (a == "--forbid-include" && has1) {
      rules.forbidden_includes.emplace_back(argv[++i]);
    } else if (a == "--separate" && i + 2 < argc) {
      separations.emplace_back(argv[i + 1], argv[i + 2]);
      i += 2;
    } else {
      std::fprintf(stderr, "satyrr_architecture_check: bad argument '%s'\n", argv[i]);
      return 2;
    }
  }
  std::ifstream in(graph_file);
  if (graph_file.empty() || !in) {
    std::fprintf(stderr, "satyrr_architecture_check: cannot read the graph '%s'\n",
                 graph_file.c_str());
    return 2;
  }
  std::vector<std::string> violations;
  try {
    const arch::Graph g = arch::parse_graph(in);
    violations = arch::check_cores(g, rules);
    for (const auto& [from, to] : separations) {
      const auto more = arch::check_separation(g, from, to);
      violations.insert(violations.end(), more.begin(), more.end());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "satyrr_architecture_check: %s\n", e.what());
    return 2;
  }
  for (const auto& v : violations) std::printf("violation: %s\n", v.c_str());
  std::printf("%zu violation(s); %zu core(s), %zu separation(s) checked\n", violations.size(),
              rules.cores.size(), separations.size());
  return violations.empty() ? 0 : 1;
}
