#include "architecture_check.hpp"

#include <deque>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

namespace satyrr::architecture {
namespace fs = std::filesystem;
namespace {

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, ';')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

std::string strip_link_only(std::string name) {
  const std::string open = "$<LINK_ONLY:";
  while (name.rfind(open, 0) == 0 && name.size() > open.size() && name.back() == '>') {
    name = name.substr(open.size(), name.size() - open.size() - 1);
  }
  return name;
}

bool below(const std::string& path, const std::string& dir) {
  const std::string p = fs::path(path).lexically_normal().generic_string();
  std::string d = fs::path(dir).lexically_normal().generic_string();
  while (d.size() > 1 && d.back() == '/') d.pop_back();
  return p == d || p.rfind(d + "/", 0) == 0;
}

bool is_source_file(const fs::path& p) {
  static const std::set<std::string> kExt{".hpp", ".h",   ".hh", ".hxx",
                                          ".ipp", ".cpp", ".cc", ".cxx"};
  return kExt.count(p.extension().string()) != 0;
}

// Regular source files below `dir` (none when it does not exist).
std::vector<std::string> files_below(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (auto it = fs::recursive_directory_iterator(dir, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->is_regular_file(ec) && is_source_file(it->path()))
      out.push_back(it->path().generic_string());
  }
  return out;
}

// Header names a target provides: paths of the files below its include directories.
std::map<std::string, std::string> headers_of(const Graph& g, const std::string& dir) {
  std::map<std::string, std::string> out;  // header -> target
  for (const auto& [name, t] : g.targets) {
    if (t.source_dir.empty() || !below(t.source_dir, dir)) continue;
    for (const auto& inc : t.include_dirs) {
      for (const auto& f : files_below(inc))
        out.emplace(fs::path(f).lexically_relative(inc).generic_string(), name);
    }
  }
  return out;
}

}  // namespace

std::string Graph::resolve(const std::string& name) const {
  std::string n = strip_link_only(name);
  for (int hops = 0; hops < 8; ++hops) {
    const auto a = aliases.find(n);
    if (a == aliases.end()) break;
    n = a->second;
  }
  return n;
}

Graph parse_graph(std::istream& in) {
  Graph g;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const auto tab1 = line.find('\t');
    const auto tab2 = tab1 == std::string::npos ? std::string::npos : line.find('\t', tab1 + 1);
    if (tab1 == std::string::npos)
      throw std::runtime_error("graph line " + std::to_string(number) + ": no fields");
    const std::string kind = line.substr(0, tab1);
    const std::string name =
        line.substr(tab1 + 1, tab2 == std::string::npos ? std::string::npos : tab2 - tab1 - 1);
    const std::string value = tab2 == std::string::npos ? "" : line.substr(tab2 + 1);
    if (name.empty())
      throw std::runtime_error("graph line " + std::to_string(number) + ": no target name");
    if (kind == "alias") {
      g.aliases[name] = value;
      continue;
    }
    TargetInfo& t = g.targets[name];
    if (kind == "target") {
      t.type = value;
    } else if (kind == "dir") {
      t.source_dir = value;
    } else if (kind == "link") {
      t.link = split_list(value);
    } else if (kind == "interface") {
      t.interface_link = split_list(value);
    } else if (kind == "sources") {
      t.sources = split_list(value);
    } else if (kind == "includes") {
      t.include_dirs = split_list(value);
    } else {
      throw std::runtime_error("graph line " + std::to_string(number) + ": unknown record '" +
                               kind + "'");
    }
  }
  return g;
}

std::map<std::string, std::string> reach(const Graph& g, const std::string& root) {
  std::map<std::string, std::string> chains;
  std::deque<std::string> todo;
  const auto visit = [&](const std::vector<std::string>& deps, const std::string& chain) {
    for (const auto& d : deps) {
      const std::string r = g.resolve(d);
      if (r == root || chains.count(r) != 0) continue;
      chains[r] = chain + " -> " + r;
      todo.push_back(r);
    }
  };
  const std::string start = g.resolve(root);
  const auto it = g.targets.find(start);
  if (it == g.targets.end()) return chains;
  visit(it->second.type == "INTERFACE_LIBRARY" ? it->second.interface_link : it->second.link,
        start);
  while (!todo.empty()) {
    const std::string n = todo.front();
    todo.pop_front();
    const auto t = g.targets.find(n);
    if (t != g.targets.end()) visit(t->second.interface_link, chains[n]);
  }
  return chains;
}

std::vector<Include> includes_of(const std::string& path) {
  static const std::regex kInclude(R"(^\s*#\s*include\s*[<"]([^>"]+)[>"])");
  std::vector<Include> out;
  std::ifstream in(path);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::smatch m;
    if (std::regex_search(line, m, kInclude)) out.push_back({number, m[1].str()});
  }
  return out;
}

bool matches(const std::string& header, const std::string& pattern) {
  if (pattern.empty()) return false;
  if (pattern.front() == '*') {
    const std::string suffix = pattern.substr(1);
    return header.size() >= suffix.size() &&
           header.compare(header.size() - suffix.size(), suffix.size(), suffix) == 0;
  }
  if (pattern.back() == '/') return header.rfind(pattern, 0) == 0;
  return header == pattern;
}

std::vector<std::string> check_cores(const Graph& g, const CoreRules& rules) {
  std::vector<std::string> out;
  std::set<std::string> reported_lines;
  for (const auto& core_name : rules.cores) {
    const std::string core = g.resolve(core_name);
    const auto ct = g.targets.find(core);
    if (ct == g.targets.end() || ct->second.type.empty()) {
      out.push_back("core " + core_name +
                    " is not a target of the build (renamed? update the rules)");
      continue;
    }
    const auto reached = reach(g, core);
    for (const auto& f : rules.forbidden_links) {
      const auto hit = reached.find(g.resolve(f));
      if (hit != reached.end())
        out.push_back("core " + core + " reaches " + f + ": " + hit->second);
    }
    // Files of the core and of every in-tree target it reaches.
    std::vector<std::pair<std::string, const TargetInfo*>> scanned{{core, &ct->second}};
    for (const auto& [name, chain] : reached) {
      const auto t = g.targets.find(name);
      if (t != g.targets.end() && !t->second.source_dir.empty())
        scanned.emplace_back(name, &t->second);
    }
    for (const auto& [name, t] : scanned) {
      std::vector<std::string> files = t->sources;
      for (const auto& inc : t->include_dirs) {
        const auto more = files_below(inc);
        files.insert(files.end(), more.begin(), more.end());
      }
      for (const auto& file : files) {
        for (const auto& inc : includes_of(file)) {
          for (const auto& p : rules.forbidden_includes) {
            if (!matches(inc.header, p)) continue;
            const std::string where =
                file + ":" + std::to_string(inc.line) + ": includes " + inc.header;
            if (reported_lines.insert(where).second) {
              out.push_back(where + " (" +
                            (name == core ? "core " + core : name + ", reached by core " + core) +
                            ")");
            }
          }
        }
      }
    }
  }
  return out;
}

std::vector<std::string> check_separation(const Graph& g, const std::string& from_dir,
                                          const std::string& to_dir) {
  std::vector<std::string> out;
  for (const auto& [name, t] : g.targets) {
    if (t.source_dir.empty() || !below(t.source_dir, from_dir)) continue;
    for (const auto& [reached, chain] : reach(g, name)) {
      const auto r = g.targets.find(reached);
      if (r != g.targets.end() && !r->second.source_dir.empty() &&
          below(r->second.source_dir, to_dir)) {
        out.push_back(name + " reaches " + reached + " (" + r->second.source_dir + "): " + chain);
      }
    }
  }
  const auto theirs = headers_of(g, to_dir);
  const auto ours = headers_of(g, from_dir);
  for (const auto& file : files_below(from_dir)) {
    for (const auto& inc : includes_of(file)) {
      std::error_code ec;
      if (fs::exists(fs::path(file).parent_path() / inc.header, ec) || ours.count(inc.header) != 0)
        continue;
      const auto hit = theirs.find(inc.header);
      if (hit != theirs.end()) {
        out.push_back(file + ":" + std::to_string(inc.line) + ": includes " + inc.header +
                      ", a header of " + hit->second);
      }
    }
  }
  return out;
}

}  // namespace satyrr::architecture
