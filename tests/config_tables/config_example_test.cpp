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
#include "satyrr/common/config_table_reader.hpp"
#include "satyrr/common/realtime_config_yaml.hpp"
#include "satyrr/experiment/course.hpp"
#include "satyrr/experiment/harness_config.hpp"
#include "satyrr/hmi/hmi_config_yaml.hpp"
#include "satyrr/link/link_monitor_config_yaml.hpp"
#include "satyrr/robot/control/control_config_yaml.hpp"
#include "satyrr/robot/control/robot_model_yaml.hpp"
#include "satyrr/robot/safety/safety_config_yaml.hpp"
#include "satyrr/robot/sim/sim_config_yaml.hpp"
#include "satyrr/robot_io/robot_io_config.hpp"
#include "satyrr/robot_sim_io/sim_bus_config_yaml.hpp"
#include "satyrr/tools/config_examples.hpp"

namespace {

using satyrr::tools::ExampleFile;

// Leaf key paths below `n` ("arm.hold_s"); a list of mappings gives its elements' keys
// ("cells[].axis"), any other list is a leaf (its elements are values).
void collect_keys(const YAML::Node& n, const std::string& prefix, std::set<std::string>& out) {
  for (const auto& kv : n) {
    const std::string key = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
    if (kv.second.IsMap()) {
      collect_keys(kv.second, key, out);
    } else if (kv.second.IsSequence() && kv.second.size() > 0 && kv.second[0].IsMap()) {
      for (const auto& e : kv.second) collect_keys(e, key + "[]", out);
    } else if (kv.second.IsSequence() && kv.second.size() == 0) {
      out.insert(key + "[]");  // an empty list: of values, or of mappings (matched by in_table)
    } else {
      out.insert(key);
    }
  }
}

// Key `k` of a shipped file is in the table's keys: an empty list ("cones[]") is a list of
// values the table has as a leaf ("cones", "gains") or a list of mappings ("cones[].x_m").
// (An empty list in the example, "ports[]", covers a shipped list of values, "ports".)
bool in_table(const std::set<std::string>& table, const std::string& k) {
  if (table.count(k) == 1 || table.count(k + "[]") == 1) return true;
  if (k.size() < 2 || k.compare(k.size() - 2, 2, "[]") != 0) return false;
  const std::string list = k.substr(0, k.size() - 2);
  if (table.count(list) == 1) return true;
  const auto next = table.lower_bound(k + ".");
  return next != table.end() && next->compare(0, k.size() + 1, k + ".") == 0;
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
// `only`: just these sections of the example (empty: all). A section with an empty key is the
// file's top level; `hand_read`: its top-level keys read by hand, not by a table.
void expect_shipped_keys_in_tables(const std::string& shipped, const std::string& example,
                                   const std::set<std::string>& only = {},
                                   const std::set<std::string>& hand_read = {}) {
  const std::string path = shipped.front() == '/' ? shipped : SATYRR_CONFIG_DIR "/" + shipped;
  const YAML::Node file = YAML::LoadFile(path);
  for (const auto& s : example_for(example).sections) {
    if (!only.empty() && only.count(s.key) == 0) continue;
    const std::set<std::string> table =
        keys_of(s.key.empty() ? YAML::Load(s.yaml) : YAML::Load(s.yaml)[s.key]);
    ASSERT_FALSE(table.empty()) << s.key;
    YAML::Node section = s.key.empty() ? YAML::Clone(file) : file[s.key];
    for (const auto& k : hand_read) section.remove(k);
    const std::set<std::string> given = keys_of(section);
    std::string omitted;
    for (const auto& k : given) {
      EXPECT_TRUE(in_table(table, k)) << shipped << ": " << s.key << "." << k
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
  // The three maps are read by parse_two_slope_map / parse_tilt_map (pilot_profile.hpp).
  for (const std::string pilot : {"pilots/pilot_a.yaml", "pilots/pilot_b.yaml"}) {
    expect_shipped_keys_in_tables(pilot, "pilots/profile.yaml", {},
                                  {"velocity_mapping", "yaw_mapping", "acceleration_mapping"});
  }
}

TEST(ConfigExample, when_shipped_io_and_experiment_configs_read_expect_every_key_in_a_table) {
  expect_shipped_keys_in_tables("robot_io.yaml", "robot_io.yaml");
  expect_shipped_keys_in_tables(SATYRR_EXPERIMENTS_DIR "/harness.yaml", "experiments/harness.yaml");
  expect_shipped_keys_in_tables(SATYRR_EXPERIMENTS_DIR "/three_cone_weave.yaml",
                                "experiments/course.yaml");
  expect_shipped_keys_in_tables(SATYRR_EXPERIMENTS_DIR "/straight_line.yaml",
                                "experiments/course.yaml");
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
  const auto io = satyrr::robot_io::parse_robot_io_config(robot.section("io"));
  EXPECT_EQ(
      satyrr::fields::example_yaml("io", io, "robot hardware I/O (the keys of robot_io.yaml)"),
      yaml_of("robot.yaml", "io"));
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

// The top-level examples and the new sections, read back: the same text again.
template <class C>
C read_back_top(const std::string& yaml, const std::string& name) {
  auto root = satyrr::config::ConfigSection::load_string(yaml, name);
  C c;
  satyrr::config::read_table(root, c);
  return c;
}

TEST(ConfigExample, when_generated_io_hmi_and_experiment_examples_read_back_expect_defaults) {
  using satyrr::config::ConfigSection;
  using satyrr::fields::example_yaml;
  using satyrr::fields::example_yaml_top;
  namespace hmi = satyrr::hmi;
  namespace ex = satyrr::experiment;

  const auto& io_example = example_for("robot_io.yaml");
  const auto io = satyrr::robot_io::parse_robot_io_config(
      ConfigSection::load_string(example_text(io_example), "robot_io.yaml"));
  EXPECT_EQ(example_yaml_top(io, "robot hardware I/O"), yaml_of("robot_io.yaml", ""));
  EXPECT_EQ(io.motors.motors[3].name, "wheel_right");
  EXPECT_EQ(io.motors.motors[3].can_id, 4U);

  auto devices =
      ConfigSection::load_string(example_text(example_for("hmi_devices.yaml")), "hmi_devices.yaml");
  const auto ff = hmi::parse_force_feedback(devices.section("force_feedback"));
  EXPECT_EQ(example_yaml("force_feedback", ff,
                         "the robot's disturbance rendered on the torso "
                         "(robot_agent/safety/FORCE_FEEDBACK.md)"),
            yaml_of("hmi_devices.yaml", "force_feedback"));
  EXPECT_DOUBLE_EQ(ff.max_age_s, hmi::ForceFeedbackConfig{}.max_age_s);
  const hmi::TorsoGeometry torso = hmi::parse_torso_geometry(devices.section("torso"));
  EXPECT_EQ(example_yaml("torso", torso, "the torso's two actuators"),
            yaml_of("hmi_devices.yaml", "torso"));
  // The default plate (six cells at the origin) is singular: its values read back through the
  // table alone, without the rules (the shipped file gives the geometry).
  hmi::ForcePlateConfig plate;
  auto plate_section = devices.section("force_plate");
  satyrr::config::TableReader plate_reader(plate_section);
  visit_fields(plate_reader, plate);
  plate_section.finish();
  EXPECT_EQ(example_yaml("force_plate", plate, "the force plate (give the six cells' geometry)"),
            yaml_of("hmi_devices.yaml", "force_plate"));
  hmi::HmiConfig hmi_config;
  satyrr::config::read_fields(devices, hmi_config);
  EXPECT_EQ(example_yaml_top(hmi_config), yaml_of("hmi_devices.yaml", "actuators"));
  EXPECT_DOUBLE_EQ(hmi_config.max_sample_age_s, hmi::HmiConfig{}.max_sample_age_s);
  devices.finish();

  const auto pilot = read_back_top<hmi::PilotProfile>(
      example_text(example_for("pilots/profile.yaml")), "profile.yaml");
  EXPECT_EQ(example_yaml_top(pilot,
                             "a pilot profile (pilots/*.yaml) without its three maps "
                             "(velocity_mapping, yaw_mapping, acceleration_mapping)"),
            yaml_of("pilots/profile.yaml", ""));

  const auto harness = read_back_top<ex::HarnessConfig>(
      example_text(example_for("experiments/harness.yaml")), "harness.yaml");
  EXPECT_EQ(example_yaml_top(harness, "the experiment harness (deploy/experiments)"),
            yaml_of("experiments/harness.yaml", ""));
  const auto course = read_back_top<ex::Course>(
      example_text(example_for("experiments/course.yaml")), "course.yaml");
  EXPECT_EQ(example_yaml_top(course,
                             "a course (deploy/experiments: straight_line.yaml, "
                             "three_cone_weave.yaml), here with one cone"),
            yaml_of("experiments/course.yaml", ""));
  EXPECT_EQ(course.cone_count, 1);
  EXPECT_NO_THROW(course.validate());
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
