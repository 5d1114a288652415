// Positive control of the architecture check: a small tree with one violation of each kind
// (a core linking yaml-cpp through a dependency's private link, a core header including
// yaml-cpp, a core source including the loop timer, a dependency's header including Fast DDS,
// an hmi target linking and including robot code) must be reported, a clean one must not,
// and the program must exit 1 on the bad tree and 0 on the clean one.
#include "architecture_check.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
namespace arch = satyrr::architecture;

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

bool any_contains(const std::vector<std::string>& v, const std::string& part) {
  return std::any_of(v.begin(), v.end(),
                     [&](const std::string& s) { return s.find(part) != std::string::npos; });
}

class ArchitectureFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    root = fs::temp_directory_path() / ("satyrr_arch_" + std::to_string(::getpid()));
    fs::remove_all(root);
    const std::string r = root.generic_string();
    write(root / "core/include/core/a.hpp",
          "#pragma once\n#include <vector>\n#include <yaml-cpp/yaml.h>\n");
    write(root / "core/src/a.cpp",
          "#include \"core/a.hpp\"\n  #  include \"satyrr/common/loop_timer.hpp\"\n");
    write(root / "dep/include/dep/d.hpp", "#pragma once\n#include <fastdds/dds/topic/Topic.hpp>\n");
    write(root / "clean/include/clean/c.hpp",
          "#pragma once\n#include <vector>\n#include \"dep_free.hpp\"\n");
    write(root / "clean/src/c.cpp", "#include \"clean/c.hpp\"\n");
    write(root / "robot/include/satyrr/robot/r.hpp", "#pragma once\n");
    write(root / "hmi/include/satyrr/hmi/h.hpp", "#pragma once\n#include \"satyrr/robot/r.hpp\"\n");
    write(root / "hmi/app/local.hpp", "#pragma once\n");
    write(root / "hmi/app/main.cpp", "#include \"local.hpp\"\n#include \"satyrr/hmi/h.hpp\"\n");
    const std::string t = "\t";
    graph_text =
        "target" + t + "core" + t + "STATIC_LIBRARY\n" + "dir" + t + "core" + t + r + "/core\n" +
        "link" + t + "core" + t + "ns::dep;$<LINK_ONLY:warnings>\n" + "interface" + t + "core" + t +
        "ns::dep;$<LINK_ONLY:warnings>\n" + "sources" + t + "core" + t + r + "/core/src/a.cpp\n" +
        "includes" + t + "core" + t + r + "/core/include\n" + "target" + t + "dep" + t +
        "STATIC_LIBRARY\n" + "dir" + t + "dep" + t + r + "/dep\n" + "link" + t + "dep" + t +
        "yaml-cpp\n" + "interface" + t + "dep" + t + "$<LINK_ONLY:yaml-cpp>\n" + "includes" + t +
        "dep" + t + r + "/dep/include\n" + "target" + t + "warnings" + t + "INTERFACE_LIBRARY\n" +
        "dir" + t + "warnings" + t + r + "\n" + "target" + t + "yaml-cpp" + t + "IMPORTED\n" +
        "interface" + t + "yaml-cpp" + t + "\n" + "target" + t + "clean" + t + "STATIC_LIBRARY\n" +
        "dir" + t + "clean" + t + r + "/clean\n" + "link" + t + "clean" + t + "Eigen3::Eigen\n" +
        "sources" + t + "clean" + t + r + "/clean/src/c.cpp\n" + "includes" + t + "clean" + t + r +
        "/clean/include\n" + "target" + t + "robot_lib" + t + "STATIC_LIBRARY\n" + "dir" + t +
        "robot_lib" + t + r + "/robot\n" + "includes" + t + "robot_lib" + t + r +
        "/robot/include\n" + "target" + t + "hmi_lib" + t + "STATIC_LIBRARY\n" + "dir" + t +
        "hmi_lib" + t + r + "/hmi\n" + "link" + t + "hmi_lib" + t + "ns::robot\n" + "includes" + t +
        "hmi_lib" + t + r + "/hmi/include\n" + "alias" + t + "ns::dep" + t + "dep\n" + "alias" + t +
        "ns::robot" + t + "robot_lib\n";
    std::istringstream in(graph_text);
    graph = arch::parse_graph(in);
    rules.forbidden_links = {"yaml-cpp", "fastrtps"};
    rules.forbidden_includes = {"yaml-cpp/", "fastdds/", "satyrr/common/loop_timer.hpp",
                                "*_yaml.hpp"};
  }
  void TearDown() override { fs::remove_all(root); }

  fs::path root;
  std::string graph_text;
  arch::Graph graph;
  arch::CoreRules rules;
};

TEST(ArchitectureMatch, patterns_match_exactly_a_folder_prefix_or_a_suffix) {
  EXPECT_TRUE(arch::matches("yaml-cpp/yaml.h", "yaml-cpp/"));
  EXPECT_FALSE(arch::matches("yaml-cpp-ish.h", "yaml-cpp/"));
  EXPECT_TRUE(arch::matches("thread", "thread"));
  EXPECT_FALSE(arch::matches("thread_pool.hpp", "thread"));
  EXPECT_TRUE(arch::matches("satyrr/robot/control/control_config_yaml.hpp", "*_yaml.hpp"));
  EXPECT_FALSE(arch::matches("satyrr/robot/control/control_config.hpp", "*_yaml.hpp"));
}

TEST_F(ArchitectureFixture, reach_follows_aliases_interface_links_and_link_only) {
  const auto r = arch::reach(graph, "core");
  ASSERT_EQ(r.count("yaml-cpp"), 1u);
  EXPECT_EQ(r.at("yaml-cpp"), "core -> dep -> yaml-cpp");
  EXPECT_EQ(r.count("warnings"), 1u);
  EXPECT_EQ(r.count("ns::dep"), 0u) << "aliases are resolved";
}

TEST_F(ArchitectureFixture,
       a_core_reaching_or_including_forbidden_code_is_reported_once_per_violation) {
  rules.cores = {"core"};
  const auto v = arch::check_cores(graph, rules);
  EXPECT_EQ(v.size(), 4u) << ::testing::PrintToString(v);
  EXPECT_TRUE(any_contains(v, "core core reaches yaml-cpp: core -> dep -> yaml-cpp"));
  EXPECT_TRUE(any_contains(v, "core/include/core/a.hpp:3: includes yaml-cpp/yaml.h (core core)"));
  EXPECT_TRUE(
      any_contains(v, "core/src/a.cpp:2: includes satyrr/common/loop_timer.hpp (core core)"));
  EXPECT_TRUE(any_contains(
      v,
      "dep/include/dep/d.hpp:2: includes fastdds/dds/topic/Topic.hpp (dep, reached by core core)"));
}

TEST_F(ArchitectureFixture, a_clean_core_passes_and_an_unknown_core_is_an_error) {
  rules.cores = {"clean"};
  EXPECT_TRUE(arch::check_cores(graph, rules).empty());
  rules.cores = {"renamed_core"};
  const auto v = arch::check_cores(graph, rules);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_TRUE(any_contains(v, "core renamed_core is not a target"));
}

TEST_F(ArchitectureFixture,
       hmi_linking_or_including_robot_code_is_reported_and_local_headers_are_not) {
  const auto v = arch::check_separation(graph, (root / "hmi").string(), (root / "robot").string());
  EXPECT_EQ(v.size(), 2u) << ::testing::PrintToString(v);
  EXPECT_TRUE(any_contains(v, "hmi_lib reaches robot_lib"));
  EXPECT_TRUE(any_contains(
      v, "hmi/include/satyrr/hmi/h.hpp:2: includes satyrr/robot/r.hpp, a header of robot_lib"));
  EXPECT_TRUE(
      arch::check_separation(graph, (root / "robot").string(), (root / "hmi").string()).empty());
}

int run_checker(const std::string& args) {
  const int status =
      std::system((std::string(SATYRR_ARCHITECTURE_CHECK) + " " + args + " > /dev/null").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST_F(ArchitectureFixture, a_core_including_a_file_or_socket_header_is_reported) {
  // The shipped rules forbid file and socket headers in the cores (tests/architecture/
  // CMakeLists.txt): a core that opens files belongs in a persistence or io room.
  write(root / "clean/src/c.cpp",
        "#include \"clean/c.hpp\"\n#include <fstream>\n#include <sys/socket.h>\n");
  rules.cores = {"clean"};
  rules.forbidden_includes = {"fstream", "sys/socket.h"};
  const auto v = arch::check_cores(graph, rules);
  EXPECT_EQ(v.size(), 2u) << ::testing::PrintToString(v);
  EXPECT_TRUE(any_contains(v, "clean/src/c.cpp:2: includes fstream (core clean)"));
  EXPECT_TRUE(any_contains(v, "clean/src/c.cpp:3: includes sys/socket.h (core clean)"));
}

TEST_F(ArchitectureFixture, the_program_exits_1_on_violations_0_when_clean_and_2_on_bad_input) {
  const std::string g = (root / "graph.txt").string();
  write(g, graph_text);
  const std::string r = root.string();
  EXPECT_EQ(run_checker("--graph " + g + " --core core --forbid-link yaml-cpp"), 1);
  EXPECT_EQ(run_checker("--graph " + g +
                        " --core clean --forbid-link yaml-cpp --forbid-include yaml-cpp/"),
            0);
  EXPECT_EQ(run_checker("--graph " + g + " --separate " + r + "/hmi " + r + "/robot"), 1);
  EXPECT_EQ(run_checker("--graph " + g + " --separate " + r + "/robot " + r + "/hmi"), 0);
  EXPECT_EQ(run_checker("--graph " + r + "/no_such_graph.txt --core core"), 2);
  EXPECT_EQ(run_checker("--graph " + g + " --bogus"), 2);
}

}  // namespace
