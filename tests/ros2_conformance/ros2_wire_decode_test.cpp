// Foxglove's ROS 2 readers decode the bytes the agents put on the wire (issue 25 item 4): a
// raw reader of this test (the recorder's RawPubSubType: the serialized payload as it
// arrived) captures samples of every wire topic of the topic table from a real robot_agent
// and hmi_agent on loopback, the robot driven by the simulated operator and pushed (force
// feedback). Each sample's CDR bytes go to a file with its fields as the C++ generated type
// decodes them (wire_json.hpp, generated from the .msg); decode_check.js parses the .msg files
// with @foxglove/rosmsg as rosbag2 stores them and decodes every sample with
// @foxglove/rosmsg2-serialization: no failure, under 4 bytes of end padding left over, every
// field equal. The second case hands it .msg files with a mutated layout: it must fail.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <csignal>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "satyrr/dds/participant.hpp"
#include "satyrr/recorder/project_topics.hpp"
#include "satyrr/recorder/record_sample.hpp"
#include "satyrr/testing/process.hpp"
#include "satyrr/topics/topic_table.hpp"
#include "system_fixture.hpp"
#include "wire_json.hpp"

namespace {

namespace fdds = eprosima::fastdds::dds;
using satyrr::testing::ChildProcess;
using satyrr::testing::SystemFixture;

// Samples kept per topic: the first kKeepFirst, then every kKeepEvery-th, at most kKeepMax
// (states from the start, balancing, driving and the pushes, without a 1 kHz flood).
constexpr int kKeepFirst = 40;
constexpr int kKeepEvery = 25;
constexpr std::size_t kKeepMax = 400;
constexpr std::size_t kMinSamplesPerTopic = 20;

struct Sample {
  std::vector<unsigned char> bytes;
};

struct TopicCapture : fdds::DataReaderListener {
  std::string topic;  // DDS name, rt/satyrr/robot_state
  std::string type;   // the .msg name, RobotState
  mutable std::mutex mutex;
  std::uint64_t received = 0;
  std::vector<Sample> kept;
  satyrr::recorder::RecordSample sample{};
  fdds::SampleInfo info{};

  void on_data_available(fdds::DataReader* reader) override {
    std::lock_guard<std::mutex> lock(mutex);
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const std::uint64_t i = received++;
      if ((i < kKeepFirst || i % kKeepEvery == 0) && kept.size() < kKeepMax) {
        kept.push_back({std::vector<unsigned char>(sample.data, sample.data + sample.size)});
      }
    }
  }
};

// "satyrr_v2_msgs/msg/dds_/RobotState_" -> "RobotState"; "" for a type outside the wire.
std::string msg_name(const std::string& resource) {
  const auto at = resource.find("/msg/dds_/");
  if (at == std::string::npos || resource.back() != '_') return "";
  const std::string last = resource.substr(resource.rfind('/') + 1);
  return last.substr(0, last.size() - 1);
}

std::string hex(const std::vector<unsigned char>& b) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  for (unsigned char c : b) {
    s += digits[c >> 4];
    s += digits[c & 15];
  }
  return s;
}

struct Capture {
  std::string dir;
  std::string samples_file;
  std::vector<std::string> lines;  // per topic: "<topic> <type>: <received> received, <kept> kept"
  std::map<std::string, std::size_t> kept;  // topic -> samples written
  std::map<std::string, std::string> json;  // topic -> the C++ decodes written, one a line
  std::size_t wire_topics = 0;
  std::vector<std::string> errors;
};

Capture run_capture() {
  Capture c;
  // The listeners outlive the participant that calls them (declared first, destroyed last).
  std::vector<std::unique_ptr<TopicCapture>> captures;
  SystemFixture sys(SATYRR_TEST_DOMAIN_ID);
  c.dir = sys.dir();
  satyrr::dds::DdsConfig cfg;
  cfg.profiles_file = SATYRR_PROFILES_FILE;
  cfg.participant_profile = "satyrr_loopback";
  cfg.domain_id = SATYRR_TEST_DOMAIN_ID;
  auto p = std::make_unique<satyrr::dds::Participant>(cfg, "satyrr_ros2_conformance", 6);
  for (const auto& t : satyrr::recorder::project_topics()) {
    const std::string type = msg_name(t.type);
    if (type.empty()) continue;  // the hello: not a ROS 2 type
    auto cap = std::make_unique<TopicCapture>();
    cap->topic = satyrr::topics::resolve(t.name, p->robot_name());
    cap->type = type;
    p->reader(p->topic(cap->topic, t.raw_type()), t.recorder_profile, cap.get());
    captures.push_back(std::move(cap));
  }
  c.wire_topics = captures.size();

  // The robot pushed 10 N for 0.5 s every 2 s from 5 s on: the force feedback and both
  // passivity ports carry non-zero values.
  auto robot = sys.start_robot(
      {"--set", "devices.inject.push_n=10", "--set", "devices.inject.push_after_s=5", "--set",
       "devices.inject.push_duration_s=0.5", "--set", "devices.inject.push_period_s=2"});
  // The HMI renders the force feedback (the deployed devices file with renderer: direct), so
  // its passivity port is active too.
  std::string devices = satyrr::testing::read_file(SATYRR_CONFIG_DIR "/hmi_devices.yaml");
  const auto at = devices.find("renderer: none");
  if (at == std::string::npos) {
    c.errors.push_back("hmi_devices.yaml has no 'renderer: none' to turn force feedback on");
  } else {
    devices.replace(at, 14, "renderer: direct");
  }
  satyrr::testing::write_file(c.dir + "/hmi_devices_ff.yaml", devices);
  auto hmi = sys.start_hmi(
      {"--set", "devices_file=" + c.dir + "/hmi_devices_ff.yaml", "--set", "goal.enabled=false"});
  if (sys.wait_state(satyrr::wire::SAFETY_STATE_TELEOPERATED, 25.0).t_s < 0.0) {
    c.errors.push_back("the robot never became TELEOPERATED; robot: " + robot->stderr_text() +
                       " hmi: " + hmi->stderr_text());
  }
  std::this_thread::sleep_for(std::chrono::seconds(6));
  hmi->signal(SIGTERM);
  if (hmi->wait(15) != 0) c.errors.push_back("hmi_agent did not exit 0: " + hmi->stderr_text());
  robot->signal(SIGTERM);
  if (robot->wait(15) != 0)
    c.errors.push_back("robot_agent did not exit 0: " + robot->stderr_text());
  p.reset();  // no listener runs from here on

  c.samples_file = c.dir + "/wire_samples.jsonl";
  std::ofstream out(c.samples_file);
  for (const auto& cap : captures) {
    std::size_t written = 0;
    for (const auto& s : cap->kept) {
      std::string json;
      if (!satyrr::ros2_conformance::decode_to_json(cap->type, s.bytes.data(), s.bytes.size(),
                                                    json)) {
        c.errors.push_back("the C++ generated " + cap->type + " type cannot decode a sample of " +
                           cap->topic);
        continue;
      }
      out << "{\"topic\":\"" << cap->topic << "\",\"type\":\"" << cap->type << "\",\"cdr\":\""
          << hex(s.bytes) << "\",\"cpp\":" << json << "}\n";
      c.json[cap->topic] += json + "\n";
      ++written;
    }
    c.kept[cap->topic] = written;
    c.lines.push_back(cap->topic + " " + cap->type + ": " + std::to_string(cap->received) +
                      " received, " + std::to_string(written) + " written");
  }
  return c;
}

const Capture& capture() {
  static const Capture c = run_capture();
  return c;
}

struct NodeRun {
  int rc = -1;
  std::string out;
};

NodeRun decode_check(const std::string& msg_dir, const std::string& samples) {
  setenv("NODE_PATH", SATYRR_NODE_MODULES, 1);
  ChildProcess node(SATYRR_NODE, {SATYRR_DECODE_CHECK, msg_dir, SATYRR_WIRE_PACKAGE, samples},
                    samples + ".node");
  NodeRun r;
  const auto rc = node.wait(60);
  r.rc = rc.has_value() ? *rc : -1;
  r.out = node.stdout_text() + node.stderr_text();
  return r;
}

void replace_line(const std::string& file, const std::string& from, const std::string& to) {
  std::string text = satyrr::testing::read_file(file);
  const auto at = text.find("\n" + from + "\n");
  ASSERT_NE(at, std::string::npos) << "mutation: no line '" << from << "' in " << file;
  text.replace(at + 1, from.size(), to);
  satyrr::testing::write_file(file, text);
}

TEST(Ros2WireDecode, when_foxglove_decodes_every_topic_the_agents_publish_expect_the_cpp_values) {
  const Capture& c = capture();
  for (const auto& e : c.errors) ADD_FAILURE() << e;
  for (const auto& l : c.lines) std::cout << l << "\n";
  ASSERT_EQ(c.wire_topics, 8U) << "the topic table's wire topics";
  for (const auto& [topic, n] : c.kept) {
    EXPECT_GE(n, kMinSamplesPerTopic) << topic << ": too few samples captured";
  }
  // The samples are of a running system, not of defaults: the robot teleoperated, the force
  // feedback valid, LinkStats of both sides.
  namespace topics = satyrr::topics;
  const auto has = [&](const topics::Topic& row, const std::string& text) {
    const auto it = c.json.find(topics::dds_name(row));
    return it != c.json.end() && it->second.find(text) != std::string::npos;
  };
  EXPECT_TRUE(
      has(topics::kRobotState,
          "\"safety_state\":" + std::to_string(satyrr::wire::SAFETY_STATE_TELEOPERATED) + ","));
  EXPECT_TRUE(has(topics::kForceFeedback, "\"valid\":true"));
  EXPECT_TRUE(has(topics::kPassivityPortHmi, "\"valid\":true"));
  EXPECT_TRUE(
      has(topics::kLinkStats, "\"side\":" + std::to_string(satyrr::wire::LINK_SIDE_HMI) + ","));
  EXPECT_TRUE(
      has(topics::kLinkStats, "\"side\":" + std::to_string(satyrr::wire::LINK_SIDE_ROBOT) + ","));

  const NodeRun r = decode_check(SATYRR_WIRE_MSG_DIR, c.samples_file);
  std::cout << r.out;
  EXPECT_EQ(r.rc, 0) << r.out;
  std::size_t ok_lines = 0;
  for (std::size_t at = r.out.find("ok   "); at != std::string::npos;
       at = r.out.find("ok   ", at + 1)) {
    ++ok_lines;
  }
  EXPECT_EQ(ok_lines, c.kept.size()) << "one passing line per topic";
}

// Positive control: the same captured bytes against .msg files whose layout no longer
// matches: RobotState with two float64 fields swapped (the same size: only the values tell)
// and LinkStats with a uint32 widened to uint64 (the sizes differ). Both types must fail and
// every other topic still pass.
TEST(Ros2WireDecode, when_the_msg_files_are_mutated_expect_the_check_to_fail_for_those_types) {
  const Capture& c = capture();
  ASSERT_TRUE(c.errors.empty()) << "capture failed (see the first case)";
  const std::string dir = c.dir + "/mutated_msg";
  std::filesystem::create_directories(dir);
  for (const auto& e : std::filesystem::directory_iterator(SATYRR_WIRE_MSG_DIR)) {
    std::filesystem::copy_file(e.path(), dir + "/" + e.path().filename().string());
  }
  ASSERT_NO_FATAL_FAILURE(replace_line(dir + "/RobotState.msg", "float64 pitch_rad",
                                       "float64 pitch_rate_radps_swapped"));
  ASSERT_NO_FATAL_FAILURE(
      replace_line(dir + "/RobotState.msg", "float64 pitch_rate_radps", "float64 pitch_rad"));
  ASSERT_NO_FATAL_FAILURE(replace_line(dir + "/RobotState.msg", "float64 pitch_rate_radps_swapped",
                                       "float64 pitch_rate_radps"));
  ASSERT_NO_FATAL_FAILURE(
      replace_line(dir + "/LinkStats.msg", "uint32 deadline_missed", "uint64 deadline_missed"));
  const NodeRun r = decode_check(dir, c.samples_file);
  std::cout << r.out;
  EXPECT_EQ(r.rc, 1) << "the check must fail (exit 1), not pass or crash:\n" << r.out;
  namespace topics = satyrr::topics;
  const auto line = [](const char* verdict, const char* type, const topics::Topic& row) {
    return std::string(verdict) + " " + type + " " + topics::dds_name(row);
  };
  EXPECT_NE(r.out.find(line("FAIL", "RobotState", topics::kRobotState)), std::string::npos);
  EXPECT_NE(r.out.find("pitch_rad: foxglove"), std::string::npos) << "the swapped field named";
  EXPECT_NE(r.out.find(line("FAIL", "LinkStats", topics::kLinkStats)), std::string::npos);
  EXPECT_NE(r.out.find(line("ok  ", "TeleopCommand", topics::kTeleopCommand)), std::string::npos);
  EXPECT_NE(r.out.find(line("ok  ", "PassivityPort", topics::kPassivityPortHmi)),
            std::string::npos);
}

}  // namespace
