// satyrr_config_example [FILE]: prints the commented example of a shipped config file
// (robot.yaml, robot_model.yaml, ...), generated from the field tables; no argument: lists them.
#include <cstdio>
#include <string>

#include "satyrr/tools/config_examples.hpp"

int main(int argc, char** argv) {
  const auto files = satyrr::tools::config_examples();
  if (argc != 2) {
    std::fprintf(stderr, "usage: satyrr_config_example FILE\nfiles:");
    for (const auto& f : files) std::fprintf(stderr, " %s", f.name.c_str());
    std::fprintf(stderr, "\n");
    return 2;
  }
  const std::string want = argv[1];
  for (const auto& f : files) {
    if (f.name == want || f.name == want + ".yaml") {
      std::fputs(satyrr::tools::example_text(f).c_str(), stdout);
      return 0;
    }
  }
  std::fprintf(stderr, "satyrr_config_example: no example for '%s'\n", argv[1]);
  return 2;
}
