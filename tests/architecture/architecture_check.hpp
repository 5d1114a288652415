#pragma once
// The layering rules of the tree, checked on the build's own link graph and on the sources.
//
// The graph is the file tests/architecture/CMakeLists.txt generates (file(GENERATE), so the
// link lists are CMake's own values): one record per line, tab-separated,
//     target <name> <TYPE>          dir <name> <SOURCE_DIR>
//     link <name> <LINK_LIBRARIES>  interface <name> <INTERFACE_LINK_LIBRARIES>
//     sources <name> <files>        includes <name> <own INTERFACE_INCLUDE_DIRECTORIES>
//     alias <alias> <target>
// with ';'-separated lists. A target reaches everything in its LINK_LIBRARIES and, from each
// of those, their INTERFACE_LINK_LIBRARIES, recursively; $<LINK_ONLY:x> counts (a static
// library's private dependencies end up in every program that links it).
#include <istream>
#include <map>
#include <string>
#include <vector>

namespace satyrr::architecture {

struct TargetInfo {
  std::string type;
  std::string source_dir;
  std::vector<std::string> link;            // LINK_LIBRARIES (not for interface libraries)
  std::vector<std::string> interface_link;  // INTERFACE_LINK_LIBRARIES
  std::vector<std::string> sources;         // absolute
  std::vector<std::string> include_dirs;    // the target's own, absolute
};

struct Graph {
  std::map<std::string, TargetInfo> targets;
  std::map<std::string, std::string> aliases;  // satyrr::common -> satyrr_common
  std::string resolve(const std::string& name) const;
};

// Throws std::runtime_error naming the line of a malformed record.
Graph parse_graph(std::istream& in);

// Every target (or plain library name) `root` reaches, with the chain that reaches it:
// "satyrr_hmi_core -> satyrr_common -> yaml-cpp".
std::map<std::string, std::string> reach(const Graph& g, const std::string& root);

struct Include {
  int line = 0;
  std::string header;  // as written between the quotes or angle brackets
};
// The #include lines of a file (a file that cannot be read has none).
std::vector<Include> includes_of(const std::string& path);

// A header name matches a pattern when it equals it, starts with it (a pattern ending in
// '/': a folder, "yaml-cpp/"), or ends with it (a pattern starting with '*': "*_yaml.hpp").
bool matches(const std::string& header, const std::string& pattern);

struct CoreRules {
  std::vector<std::string> cores;               // target names
  std::vector<std::string> forbidden_links;     // target or library names
  std::vector<std::string> forbidden_includes;  // header patterns
};

// Each core must reach no forbidden target, and no source or header of the core or of any
// in-tree target it reaches may include a forbidden header. One message per violation.
std::vector<std::string> check_cores(const Graph& g, const CoreRules& rules);

// No target whose SOURCE_DIR is below `from_dir` reaches a target below `to_dir`, and no file
// below `from_dir` includes a header of a target below `to_dir` (one that neither sits next
// to the including file nor is provided by a target below `from_dir`).
std::vector<std::string> check_separation(const Graph& g, const std::string& from_dir,
                                          const std::string& to_dir);

}  // namespace satyrr::architecture
