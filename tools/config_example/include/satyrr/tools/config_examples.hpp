#pragma once
// The commented example of the shipped config files' sections that have a field table
// (satyrr/common/config_fields.hpp): every key with its default, range and why.
#include <string>
#include <vector>

namespace satyrr::tools {

struct ExampleSection {
  std::string key;   // top-level key of the file, e.g. "safety"; "" for a file that is one
                     // config (robot_io.yaml, harness.yaml): its keys at the top level
  std::string yaml;  // "key:\n  ...", commented
};

struct ExampleFile {
  std::string name;  // the shipped file it documents, e.g. "robot.yaml" (deploy/config/)
  std::vector<ExampleSection> sections;
};

// Every file with at least one table-backed section, in a fixed order.
std::vector<ExampleFile> config_examples();

// The whole example of one file: a header comment, then its sections.
std::string example_text(const ExampleFile& f);

}  // namespace satyrr::tools
