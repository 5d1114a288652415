// The generated examples (satyrr_config_example) against the shipped config files: every key
// a shipped file gives is in the field table of its section, and the table keys the file
// leaves out (at their defaults) are listed in the test's output.
#include "satyrr/common/config_example.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <iostream>
#include <set>
#include <string>
#include <vector>

#include "satyrr/agent/recording_config.hpp"
#include "satyrr/common/config_reader.hpp"
#include "satyrr/common/realtime_config_yaml.hpp"
#include "satyrr/hmi/hmi_config_yaml.hpp"
#include "satyrr/link/link_monitor_config_yaml.hpp"
#include "satyrr/robot/control/control_config_yaml.hpp"
#include "satyrr/robot/control/robot_model_yaml.hpp"
#include "satyrr/robot/safety/safety_config_yaml.hpp"
#include "satyrr/robot/sim/sim_config_yaml.hpp"
#include "satyrr/robot_sim_io/sim_bus_config_yaml.hpp"
#include "satyrr/tools/config_examples.hpp"

namespace {

using satyrr::tools::ExampleFile;

// Leaf key paths below `n` ("arm.hold_s"); a list is a leaf (its elements are values).
void collect_keys(const YAML::Node& n, const std::string& prefix, std::set<std::string>& out) {
  for (const auto& kv : n) {
    const std::string key = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
    if (kv.second.IsMap()) {
      collect_keys(kv.second, key, out);
    } else {
      out.insert(key);
    }
  }
}

std::set<std::string> keys_of(const YAML::Node& section) {
  std::set<std::string> out;
  if (section && section.IsMap()) collect_keys(section, "", out);
  return out;
}

const ExampleFile& example_for(const std::string& name) {
  static const std::vector<ExampleFile> files = satyrr::tools::config_examples();
  for (const auto& f : files) {
    if (f.name == name) return f;
  }
  throw std::runtime_error("no example for " + name);
}

const std::string& yaml_of(const std::string& file, const std::string& key) {
  for (const auto& s : example_for(file).sections) {
    if (s.key == key) return s.yaml;
  }
  throw std::runtime_error("no section " + key + " in the example of " + file);
}

// `shipped` (a path below deploy/config, or absolute) documented by the example of `example`.
// `only`: just these sections of the example (empty: all).
void expect_shipped_keys_in_tables(const std::string& shipped, const std::string& example,
                                   const std::set<std::string>& only = {}) {
  const std::string path = shipped.front() == '/' ? shipped : SATYRR_CONFIG_DIR "/" + shipped;
  const YAML::Node file = YAML::LoadFile(path);
  for (const auto& s : example_for(example).sections) {
    if (!only.empty() && only.count(s.key) == 0) continue;
    const std::set<std::string> table = keys_of(YAML::Load(s.yaml)[s.key]);
    ASSERT_FALSE(table.empty()) << s.key;
    const std::set<std::string> given = keys_of(file[s.key]);
    std::string omitted;
    for (const auto& k : given) {
      EXPECT_TRUE(table.count(k) == 1) << shipped << ": " << s.key << "." << k
                                       << " is not in the field table of `" << s.key << "`";
    }
    for (const auto& k : table) {
      if (given.count(k) == 0) omitted += " " + k;
    }
    std::cout << shipped << ": " << s.key << ": " << given.size() << " of " << table.size()
              << " table keys given; omitted (defaults):" << (omitted.empty() ? " none" : omitted)
              << "\n";
  }
}

TEST(ConfigExample, when_shipped_robot_configs_read_expect_every_key_in_a_field_table) {
  expect_shipped_keys_in_tables("robot.yaml", "robot.yaml");
  expect_shipped_keys_in_tables("sim/robot.yaml", "robot.yaml");
  expect_shipped_keys_in_tables(SATYRR_SAFETY_EXAMPLE_YAML, "robot.yaml", {"safety"});
  expect_shipped_keys_in_tables("robot_model.yaml", "robot_model.yaml");
}

TEST(ConfigExample, when_shipped_hmi_configs_read_expect_every_key_in_a_field_table) {
  expect_shipped_keys_in_tables("hmi_devices.yaml", "hmi_devices.yaml");
  expect_shipped_keys_in_tables("hmi.yaml", "hmi.yaml");
  expect_shipped_keys_in_tables("sim/hmi.yaml", "hmi.yaml");
}

// What the tool prints is valid config: read back through the parsers it gives the defaults,
// so printing the parsed config again gives the same text.
TEST(ConfigExample, when_generated_example_read_back_expect_the_defaults) {
  using satyrr::config::ConfigSection;
  namespace ctl = satyrr::robot::control;
  namespace saf = satyrr::robot::safety;
  auto robot = ConfigSection::load_string(example_text(example_for("robot.yaml")), "robot.yaml");
  const saf::SafetyConfig safety = saf::parse_safety_config(robot.section("safety"));
  const auto bus = satyrr::robot_sim_io::parse_sim_bus_config(robot.section("sim_bus"));
  EXPECT_EQ(satyrr::fields::example_yaml("sim_bus", bus,
                                         "frame-level simulated devices (io backends sim_can, "
                                         "sim_packets)"),
            yaml_of("robot.yaml", "sim_bus"));
  // The sections both agents share, read back the same way.
  for (const std::string file : {"robot.yaml", "hmi.yaml"}) {
    auto agent = file == "robot.yaml"
                     ? robot
                     : ConfigSection::load_string(example_text(example_for(file)), file);
    const auto rt = satyrr::parse_realtime_config(agent.section("realtime"));
    const auto link = satyrr::link::parse_link_monitor_config(agent.section("link"));
    const auto rec = satyrr::agent::parse_recording_config(agent.section("recording"), "/");
    EXPECT_EQ(satyrr::fields::example_yaml("realtime", rt, "the loop thread and DDS threads"),
              yaml_of(file, "realtime"));
    EXPECT_EQ(satyrr::fields::example_yaml("link", link, "the link monitor"),
              yaml_of(file, "link"));
    EXPECT_EQ(satyrr::fields::example_yaml("recording", rec, "in-agent recording (default off)"),
              yaml_of(file, "recording"));
    agent.finish();
  }
  EXPECT_EQ(satyrr::fields::example_yaml("safety", safety,
                                         "safety supervisor (robot_agent/safety/SAFETY.md)"),
            yaml_of("robot.yaml", "safety"));

  const auto& model_example = example_for("robot_model.yaml");
  auto root = ConfigSection::load_string(example_text(model_example), "robot_model.yaml");
  const ctl::RobotModel model = ctl::parse_robot_model(root.section("model"));
  const ctl::ControlConfig control = ctl::parse_control_config(root.section("control"), model);
  EXPECT_EQ(satyrr::fields::example_yaml("model", model, "physical parameters of SATYRR"),
            yaml_of("robot_model.yaml", "model"));
  EXPECT_EQ(satyrr::fields::example_yaml("control", control, "balance controller"),
            yaml_of("robot_model.yaml", "control"));
  EXPECT_DOUBLE_EQ(control.loop_period_s, 1.0 / 833.0);
  const satyrr::robot::sim::SimConfig sim =
      satyrr::robot::sim::parse_sim_config(root.section("sim"), model);
  EXPECT_EQ(satyrr::fields::example_yaml("sim", sim,
                                         "plant simulation (the plant is the model section above)"),
            yaml_of("robot_model.yaml", "sim"));
  root.finish();
}

TEST(ConfigExample, when_generated_hmi_example_read_back_expect_the_defaults) {
  const auto& example = example_for("hmi_devices.yaml");
  auto root = satyrr::config::ConfigSection::load_string(example_text(example), "hmi_devices.yaml");
  const auto ff = satyrr::hmi::parse_force_feedback(root.section("force_feedback"));
  root.finish();
  EXPECT_EQ(satyrr::fields::example_yaml("force_feedback", ff,
                                         "the robot's disturbance rendered on the torso "
                                         "(robot_agent/safety/FORCE_FEEDBACK.md)"),
            yaml_of("hmi_devices.yaml", "force_feedback"));
  EXPECT_DOUBLE_EQ(ff.max_age_s, satyrr::hmi::ForceFeedbackConfig{}.max_age_s);
}

TEST(ConfigExample, when_generated_expect_each_key_commented_with_its_range_and_why) {
  const std::string& yaml = yaml_of("robot.yaml", "safety");
  EXPECT_NE(yaml.find("safety:\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("(must be in [0.005, 5])\n  command_stale_s: 0.1\n"), std::string::npos)
      << yaml;
  EXPECT_NE(yaml.find("(one of {rising_edge, hold})\n    trigger: rising_edge\n"),
            std::string::npos)
      << yaml;
  EXPECT_NE(yaml.find("  latch_file: 'estop_latch'\n"), std::string::npos) << yaml;
}

}  // namespace
