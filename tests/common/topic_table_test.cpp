// The topic table (idl/topics.tsv -> satyrr/topics/topic_table.hpp): one row per topic, its
// QoS profiles exist, its types are the generated ones, and no topic name is written as a
// literal anywhere else in the tree (the edges, recorder, replay, monitor, trace, interop
// client and tests all read the table; satyrr-pki reads the file).
#include "satyrr/topics/topic_table.hpp"

#include <gtest/gtest.h>
#include <satyrr_hello/HelloPubSubTypes.h>
#include <satyrr_msgs/ForceFeedbackPubSubTypes.h>
#include <satyrr_msgs/HmiStatePubSubTypes.h>
#include <satyrr_msgs/LinkStatsPubSubTypes.h>
#include <satyrr_msgs/OperatorControlPubSubTypes.h>
#include <satyrr_msgs/PassivityPortPubSubTypes.h>
#include <satyrr_msgs/RobotStatePubSubTypes.h>
#include <satyrr_msgs/TeleopCommandPubSubTypes.h>

#include <filesystem>
#include <fstream>
#include <satyrr_msgs/wire.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
namespace topics = satyrr::topics;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// "file:line: "name"" for every quoted topic name of the table in `text`: a string literal of
// one word that ends as a row's name does after its {robot} (rt/alpha/robot_state,
// satyrr/robot_state, /robot_state) or, for a name that ends in {robot} (the hello), starts as
// it does before it (satyrr/hello/alpha). A quote escaped inside another literal (this test's
// own fixtures) is not one.
std::vector<std::string> literal_topic_names(const std::string& file, const std::string& text) {
  std::vector<std::string> hits;
  const auto add = [&](std::size_t open, std::size_t close) {
    const std::string quoted = text.substr(open, close + 1 - open);
    if (quoted.find_first_of(" \n\t") != std::string::npos) return;
    if (text[close - 1] == '\\' || (open > 0 && text[open - 1] == '\\')) return;
    const auto line =
        1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(open), '\n');
    hits.push_back(file + ":" + std::to_string(line) + ": " + quoted);
  };
  for (const topics::Topic& t : topics::kAll) {
    const std::string name(t.name);
    const std::size_t at_robot = name.find(topics::kRobotPlaceholder);
    const std::string head = name.substr(0, at_robot);
    const std::string tail = name.substr(at_robot + topics::kRobotPlaceholder.size());
    if (!tail.empty()) {
      const std::string end = tail + "\"";
      for (std::size_t at = text.find(end); at != std::string::npos; at = text.find(end, at + 1)) {
        const std::size_t open = at == 0 ? std::string::npos : text.rfind('"', at - 1);
        if (open != std::string::npos) add(open, at + end.size() - 1);
      }
    } else {
      const std::string begin = "\"" + head;
      for (std::size_t at = text.find(begin); at != std::string::npos;
           at = text.find(begin, at + 1)) {
        const std::size_t close = text.find('"', at + 1);
        if (close != std::string::npos) add(at, close);
      }
    }
  }
  return hits;
}

bool is_code(const fs::path& p) {
  static const std::set<std::string> kExt = {".cpp",   ".hpp", ".c",   ".h",    ".py",   ".sh",
                                             ".cmake", ".txt", ".xml", ".yaml", ".html", ".js"};
  const std::string name = p.filename().string();
  return kExt.count(p.extension().string()) != 0 || name == "satyrr-pki" ||
         name.rfind("satyrr-", 0) == 0;
}

}  // namespace

TEST(TopicTable, when_read_expect_unique_keys_and_names_and_every_role_written_and_read) {
  std::set<std::string> keys, names;
  for (const topics::Topic& t : topics::kAll) {
    EXPECT_TRUE(keys.insert(t.key).second) << t.key;
    EXPECT_TRUE(names.insert(t.name).second) << t.name;
    EXPECT_NE(t.writers, 0U) << t.name << ": nobody writes it";
    EXPECT_NE(t.readers, 0U) << t.name << ": nobody reads it";
    EXPECT_TRUE(t.read_by(topics::kRoleRecorder)) << t.name << ": the recorder records every topic";
  }
  EXPECT_EQ(topics::kAll.size(), 9U);
}

TEST(TopicTable, when_compared_with_the_dds_profiles_expect_every_qos_profile_to_exist) {
  const std::string xml = slurp(fs::path(SATYRR_SOURCE_DIR) / "deploy/dds/satyrr_profiles.xml");
  ASSERT_FALSE(xml.empty());
  for (const topics::Topic& t : topics::kAll) {
    for (const char* profile : {t.writer_qos, t.reader_qos, t.recorder_qos}) {
      EXPECT_NE(xml.find(std::string("profile_name=\"") + profile + "\""), std::string::npos)
          << t.name << ": no profile " << profile << " in deploy/dds/satyrr_profiles.xml";
    }
  }
}

TEST(TopicTable, when_compared_with_the_generated_types_expect_each_row_to_name_its_type) {
  namespace w = satyrr::wire;
  EXPECT_TRUE(topics::kTeleopCommand.has_type(w::TeleopCommandPubSubType().getName()));
  EXPECT_TRUE(topics::kOperatorControl.has_type(w::OperatorControlPubSubType().getName()));
  EXPECT_TRUE(topics::kHmiState.has_type(w::HmiStatePubSubType().getName()));
  EXPECT_TRUE(topics::kRobotState.has_type(w::RobotStatePubSubType().getName()));
  EXPECT_TRUE(topics::kForceFeedback.has_type(w::ForceFeedbackPubSubType().getName()));
  EXPECT_TRUE(topics::kLinkStats.has_type(w::LinkStatsPubSubType().getName()));
  EXPECT_TRUE(topics::kPassivityPortRobot.has_type(w::PassivityPortPubSubType().getName()));
  EXPECT_TRUE(topics::kPassivityPortHmi.has_type(w::PassivityPortPubSubType().getName()));
  EXPECT_TRUE(topics::kHello.has_type(satyrr::hello::ProtocolHelloPubSubType().getName()));
  // A name that only ends like the type is not it.
  EXPECT_FALSE(topics::kHello.has_type("satyrr::hello::NotProtocolHello"));
  EXPECT_FALSE(topics::kRobotState.has_type("satyrr_v2_msgs::msg::dds_::TeleopCommand_"));
}

TEST(TopicTable, when_a_file_writes_a_topic_name_literal_expect_the_scan_to_find_it) {
  // Positive control of the tree scan below.
  const auto hits = literal_topic_names(
      "fixture.cpp", "int x;\nauto* t = p.topic<T>(\"rt/alpha/robot_state\");\n");
  ASSERT_EQ(hits.size(), 1U);
  EXPECT_EQ(hits[0], "fixture.cpp:2: \"rt/alpha/robot_state\"");
  const auto hello = literal_topic_names("f.cpp", "x(\"satyrr/hello/beta\");");
  ASSERT_EQ(hello.size(), 1U);
  EXPECT_EQ(hello[0], "f.cpp:1: \"satyrr/hello/beta\"");
}

TEST(TopicTable, when_the_tree_is_scanned_expect_no_topic_name_literal_outside_the_table) {
  const fs::path root(SATYRR_SOURCE_DIR);
  std::vector<std::string> hits;
  std::size_t files = 0;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    const std::string top = fs::relative(it->path(), root).begin()->string();
    if (it->is_directory() &&
        (top.rfind("build", 0) == 0 || top[0] == '.' || top == "docs" || top == "node_modules")) {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file() || !is_code(it->path())) continue;
    ++files;
    const auto found =
        literal_topic_names(fs::relative(it->path(), root).string(), slurp(it->path()));
    hits.insert(hits.end(), found.begin(), found.end());
  }
  EXPECT_GT(files, 500U) << "the scan must read the tree";
  std::string all;
  for (const auto& h : hits) all += h + "\n";
  EXPECT_TRUE(hits.empty())
      << "topic names are written only in idl/topics.tsv; use satyrr::topics:\n"
      << all;
}
