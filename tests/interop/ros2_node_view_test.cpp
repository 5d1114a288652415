// What a ROS 2 node sees of the agents (issue 25 item 5): the real robot_agent and hmi_agent,
// both named `alpha`, and satyrr_ros2_view (CycloneDDS, the DDS of rmw_cyclonedds) as
// processes on one domain. The view reads the builtin discovery topics (what `ros2 topic list
// -t` reads) and tries rmw's default and sensor-data QoS against every wire endpoint.
// Checked: every wire name is a ROS 2 name under the robot's name and every wire type ROS 2's
// DDS form of our package; each topic is announced by the roles the topic table says; and the
// matches are the ones DDS's requested/offered rules predict from deploy/dds/satyrr_profiles.xml.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <csignal>
#include <map>
#include <memory>
#include <optional>
#include <regex>
#include <set>
#include <string>

#include "satyrr/testing/process.hpp"
#include "satyrr/topics/topic_table.hpp"

namespace {

using satyrr::testing::ChildProcess;
namespace topics = satyrr::topics;

constexpr const char* kRobot = "alpha";

struct Endpoint {
  std::string topic, type, kind, role, reliability, durability, deadline_ms, lease_ms;
  int depth = 0;
};

struct ViewRun {
  std::string dir;
  std::optional<int> view_rc, robot_rc, hmi_rc;
  std::string log;
  YAML::Node view;
  std::vector<Endpoint> endpoints;  // the agents' (participants named satyrr_*_agent)
  std::map<std::string, std::string> role_of_participant;
};

class Ros2NodeView : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    run_ = std::make_unique<ViewRun>();
    ViewRun& r = *run_;
    r.dir = satyrr::testing::make_temp_dir("ros2_view");
    const std::string domain = std::to_string(SATYRR_TEST_DOMAIN_ID);
    const std::string name = std::string("dds.robot_name=") + kRobot;
    ChildProcess robot(SATYRR_ROBOT_AGENT,
                       {"-c", SATYRR_CONFIG_DIR "/robot.yaml", "--domain-id", domain, "-q",
                        "--state-dir", r.dir, "--set", name},
                       r.dir + "/robot");
    ChildProcess hmi(SATYRR_HMI_AGENT,
                     {"-c", SATYRR_CONFIG_DIR "/hmi.yaml", "--domain-id", domain, "-q", "--set",
                      "input=scripted", "--set",
                      "script.points=[{t_s: 0, forward_velocity_mps: 0.0}]", "--set", name},
                     r.dir + "/hmi");
    ChildProcess view(SATYRR_ROS2_VIEW,
                      {"--domain-id", domain, "--robot", kRobot, "--participants", "2", "--out",
                       r.dir + "/view.yaml"},
                      r.dir + "/view");
    r.view_rc = view.wait(60);
    hmi.signal(SIGINT);
    robot.signal(SIGINT);
    r.hmi_rc = hmi.wait(30);
    r.robot_rc = robot.wait(30);
    r.log = view.stderr_text() + "\n--- robot\n" + robot.stderr_text() + "\n--- hmi\n" +
            hmi.stderr_text();
    try {
      r.view = YAML::LoadFile(r.dir + "/view.yaml")["ros2_view"];
    } catch (const YAML::Exception&) {
      return;  // checked in SetUp
    }
    for (const auto& p : r.view["participants"]) {
      const auto n = p["name"].as<std::string>();
      if (n == "satyrr_robot_agent") r.role_of_participant[p["key"].as<std::string>()] = "robot";
      if (n == "satyrr_hmi_agent") r.role_of_participant[p["key"].as<std::string>()] = "hmi";
    }
    for (const auto& e : r.view["endpoints"]) {
      const auto role = r.role_of_participant.find(e["participant"].as<std::string>());
      if (role == r.role_of_participant.end()) continue;
      r.endpoints.push_back({e["topic"].as<std::string>(), e["type"].as<std::string>(),
                             e["kind"].as<std::string>(), role->second,
                             e["reliability"].as<std::string>(), e["durability"].as<std::string>(),
                             e["deadline_ms"].as<std::string>(), e["lease_ms"].as<std::string>(),
                             e["depth"].as<int>()});
    }
    std::printf("ros2 view in %s: %zu agent endpoints, discovery took %s s\n", r.dir.c_str(),
                r.endpoints.size(), r.view["discovery_s"].as<std::string>("?").c_str());
  }
  static void TearDownTestSuite() { run_.reset(); }

  void SetUp() override {
    const ViewRun& r = *run_;
    ASSERT_TRUE(r.view_rc.has_value()) << "satyrr_ros2_view did not finish within 60 s\n" << r.log;
    ASSERT_EQ(*r.view_rc, 0) << r.log;
    ASSERT_TRUE(r.view.IsMap()) << "no view output in " << r.dir << "\n" << r.log;
    ASSERT_EQ(r.role_of_participant.size(), 2U)
        << "the view did not see both agents' participants by name\n"
        << r.log;
  }

  static const YAML::Node& view() { return run_->view; }
  static std::unique_ptr<ViewRun> run_;
};

std::unique_ptr<ViewRun> Ros2NodeView::run_;

// rt/alpha/<token>: ROS 2's "rt/" prefix of a topic, then the ROS name /alpha/<token>, each
// token a ROS 2 name token (the rule of topics::valid_robot_name).
bool ros2_wire_topic(const std::string& t) {
  const std::string prefix = std::string("rt/") + kRobot + "/";
  if (t.rfind(prefix, 0) != 0) return false;
  return topics::valid_robot_name(t.substr(prefix.size()));
}

TEST_F(Ros2NodeView, when_a_ros2_node_lists_the_topics_expect_ros2_names_and_types_only) {
  const std::regex wire_type(std::string("^") + SATYRR_WIRE_PACKAGE +
                             "::msg::dds_::[A-Z][A-Za-z0-9]*_$");
  const std::string hello = topics::resolve(topics::kHello.name, kRobot);
  ASSERT_FALSE(run_->endpoints.empty());
  for (const Endpoint& e : run_->endpoints) {
    SCOPED_TRACE(e.role + " " + e.kind + " " + e.topic + " " + e.type);
    if (e.topic == hello) {
      // The hello is not a ROS type: never versioned, keyed, under satyrr/.
      EXPECT_EQ(e.type, "satyrr::hello::ProtocolHello");
      continue;
    }
    EXPECT_TRUE(ros2_wire_topic(e.topic)) << "not rt/" << kRobot << "/<snake_case>";
    EXPECT_TRUE(std::regex_match(e.type, wire_type));
    // Nothing under the default robot name, nothing of the v1 wire (satyrr/...).
    EXPECT_EQ(e.topic.find("/satyrr/"), std::string::npos);
    EXPECT_NE(e.topic.rfind("satyrr/", 0), 0U);
    // The type is the table's for that topic.
    bool known = false;
    for (const auto& row : topics::kAll) {
      if (topics::resolve(row.name, kRobot) == e.topic) {
        known = true;
        EXPECT_TRUE(row.has_type(e.type)) << "table type " << row.type;
      }
    }
    EXPECT_TRUE(known) << "a topic not in idl/topics.tsv";
  }
}

TEST_F(Ros2NodeView, when_the_agents_announce_expect_each_topic_written_by_the_tables_roles) {
  const std::map<std::string, topics::Role> roles = {{"robot", topics::kRoleRobot},
                                                     {"hmi", topics::kRoleHmi}};
  for (const auto& row : topics::kAll) {
    const std::string name = topics::resolve(row.name, kRobot);
    for (const auto& [role, bit] : roles) {
      bool writes = false, reads = false;
      for (const Endpoint& e : run_->endpoints) {
        if (e.topic != name || e.role != role) continue;
        (e.kind == "writer" ? writes : reads) = true;
      }
      EXPECT_EQ(writes, row.written_by(bit)) << role << " writing " << name;
      // A role reads only what the table grants it (the PKI's permissions are the table's).
      if (reads) {
        EXPECT_TRUE(row.read_by(bit)) << role << " reads " << name;
      }
    }
  }
}

// The QoS the agents announce is the profiles' (what the match expectations below rest on).
TEST_F(Ros2NodeView, when_the_agents_announce_expect_the_profiles_qos) {
  struct Want {
    std::string key, kind, role, reliability, durability, deadline_ms, lease_ms;
    int depth;
  };
  const std::vector<Want> want = {
      {"teleop_command", "writer", "hmi", "best_effort", "volatile", "50.000", "1000.000", 1},
      {"teleop_command", "reader", "robot", "best_effort", "volatile", "50.000", "1000.000", 64},
      {"robot_state", "writer", "robot", "best_effort", "volatile", "50.000", "1000.000", 1},
      {"robot_state", "reader", "hmi", "best_effort", "volatile", "50.000", "1000.000", 1},
      {"operator_control", "writer", "hmi", "reliable", "transient_local", "inf", "inf", 1},
      {"operator_control", "reader", "robot", "reliable", "transient_local", "inf", "inf", 8},
      {"hmi_state", "writer", "hmi", "best_effort", "volatile", "inf", "inf", 1},
      {"force_feedback", "writer", "robot", "best_effort", "volatile", "inf", "inf", 1},
      {"force_feedback", "reader", "hmi", "best_effort", "volatile", "inf", "inf", 1},
      {"link_stats", "writer", "robot", "reliable", "volatile", "inf", "inf", 8},
      {"link_stats", "writer", "hmi", "reliable", "volatile", "inf", "inf", 8},
      {"link_stats", "reader", "robot", "reliable", "volatile", "inf", "inf", 8},
      {"link_stats", "reader", "hmi", "reliable", "volatile", "inf", "inf", 8},
      {"passivity_port_robot", "writer", "robot", "best_effort", "volatile", "inf", "inf", 1},
      {"passivity_port_hmi", "writer", "hmi", "best_effort", "volatile", "inf", "inf", 1},
      {"passivity_port_hmi", "reader", "robot", "best_effort", "volatile", "inf", "inf", 1},
  };
  for (const Want& w : want) {
    const std::string name = "rt/" + std::string(kRobot) + "/" + w.key;
    int found = 0;
    for (const Endpoint& e : run_->endpoints) {
      if (e.topic != name || e.kind != w.kind || e.role != w.role) continue;
      ++found;
      SCOPED_TRACE(w.role + " " + w.kind + " " + name);
      EXPECT_EQ(e.reliability, w.reliability);
      EXPECT_EQ(e.durability, w.durability);
      EXPECT_EQ(e.deadline_ms, w.deadline_ms);
      EXPECT_EQ(e.lease_ms, w.lease_ms);
      // History is not part of discovery (DDS's DCPSPublication has no history) and Fast DDS
      // 2.9 announces none: CycloneDDS shows its default, keep-last 1, whatever the profile's
      // depth (w.depth, kept here as the profile's value).
      EXPECT_EQ(e.depth, 1) << "the profile's depth is " << w.depth;
    }
    EXPECT_EQ(found, 1) << w.role << " " << w.kind << " " << name;
  }
}

TEST_F(Ros2NodeView, when_the_agents_have_been_probed_expect_both_to_exit_cleanly) {
  ASSERT_TRUE(run_->robot_rc.has_value()) << run_->log;
  ASSERT_TRUE(run_->hmi_rc.has_value()) << run_->log;
  EXPECT_EQ(*run_->robot_rc, 0) << run_->log;
  EXPECT_EQ(*run_->hmi_rc, 0) << run_->log;
}

// One endpoint of the view's match matrix: what DDS's requested/offered (RxO) rules predict.
struct Expect {
  const char* key;
  const char* endpoint;  // the view's endpoint: reader (we subscribe) or writer (we publish)
  const char* profile;   // ros_default | sensor_data | agents | sensor_data_deadline_50ms
  int matched;           // agents' endpoints matched
  const char* policy;    // the incompatible policy CycloneDDS reports ("none": no conflict)
  bool samples;          // readers: samples arrived; reliable writers: acknowledged
};

// The RxO rules (DDS 1.4, 2.2.3): reliability offered >= requested (RELIABLE > BEST_EFFORT),
// durability offered >= requested (TRANSIENT_LOCAL > VOLATILE), deadline offered <= requested,
// liveliness lease offered <= requested; history is not matched. rmw's default profile:
// reliable, volatile, keep-last 10, no deadline, infinite lease; sensor data: best effort,
// volatile, keep-last 5. From deploy/dds/satyrr_profiles.xml:
const std::vector<Expect> kExpected = {
    // command_writer (HMI): best effort, deadline 50 ms, lease 1 s. A reliable ROS reader asks
    // more than best effort: no match. A sensor-data reader asks for no deadline and an infinite
    // lease: our 50 ms / 1 s offer is better, it matches.
    {"teleop_command", "reader", "ros_default", 0, "reliability", false},
    {"teleop_command", "reader", "sensor_data", 1, "none", true},
    // command_reader (robot): best effort, deadline 50 ms, lease 1 s requested. A ROS publisher
    // offers no deadline (infinite > 50 ms) and an infinite lease (> 1 s): neither rmw profile
    // matches; the deadline alone is not enough, the lease fails next; the agents' profile does.
    {"teleop_command", "writer", "ros_default", 0, "deadline", false},
    {"teleop_command", "writer", "sensor_data", 0, "deadline", false},
    {"teleop_command", "writer", "sensor_data_deadline_50ms", 0, "liveliness", false},
    {"teleop_command", "writer", "agents", 1, "none", false},
    // operator_control_writer (HMI): reliable, transient-local: it offers more than either
    // profile asks, both match (a volatile reader just does not get the last sample on join).
    {"operator_control", "reader", "ros_default", 1, "none", true},
    {"operator_control", "reader", "sensor_data", 1, "none", true},
    // operator_control_reader (robot): reliable, transient-local requested. rmw's default is
    // volatile (durability fails), sensor data best effort (reliability fails first).
    {"operator_control", "writer", "ros_default", 0, "durability", false},
    {"operator_control", "writer", "sensor_data", 0, "reliability", false},
    {"operator_control", "writer", "sensor_data_deadline_50ms", 0, "reliability", false},
    {"operator_control", "writer", "agents", 1, "none", true},
    // hmi_state_writer (HMI): best effort: only sensor data matches. No agent reads HmiState
    // (the monitor and the recorder do): a ROS publisher matches no agent, and nothing conflicts.
    {"hmi_state", "reader", "ros_default", 0, "reliability", false},
    {"hmi_state", "reader", "sensor_data", 1, "none", true},
    {"hmi_state", "writer", "ros_default", 0, "none", false},
    {"hmi_state", "writer", "sensor_data", 0, "none", false},
    {"hmi_state", "writer", "agents", 0, "none", false},
    {"hmi_state", "writer", "sensor_data_deadline_50ms", 0, "none", false},
    // state_writer (robot): best effort, deadline 50 ms, lease 1 s: rclcpp::SensorDataQoS().
    {"robot_state", "reader", "ros_default", 0, "reliability", false},
    {"robot_state", "reader", "sensor_data", 1, "none", true},
    // force_feedback_writer, passivity_port_writer (robot): best effort.
    {"force_feedback", "reader", "ros_default", 0, "reliability", false},
    {"force_feedback", "reader", "sensor_data", 1, "none", true},
    {"passivity_port_robot", "reader", "ros_default", 0, "reliability", false},
    {"passivity_port_robot", "reader", "sensor_data", 1, "none", true},
    // link_stats_writer (robot and HMI): reliable, volatile: both profiles match both writers.
    {"link_stats", "reader", "ros_default", 2, "none", true},
    {"link_stats", "reader", "sensor_data", 2, "none", true},
    // link_stats_reader (robot and HMI): reliable requested: rmw's default matches (and is
    // acknowledged by both), sensor data does not.
    {"link_stats", "writer", "ros_default", 2, "none", true},
    {"link_stats", "writer", "sensor_data", 0, "reliability", false},
    {"link_stats", "writer", "agents", 2, "none", true},
    {"link_stats", "writer", "sensor_data_deadline_50ms", 0, "reliability", false},
    // passivity_port_writer (HMI): best effort; the HMI publishes its port only with a force
    // feedback renderer (deploy/config/hmi_devices.yaml, renderer: none), so no samples here.
    {"passivity_port_hmi", "reader", "ros_default", 0, "reliability", false},
    {"passivity_port_hmi", "reader", "sensor_data", 1, "none", false},
    // passivity_port_reader (robot): best effort, nothing else requested: every profile
    // matches (best-effort readers acknowledge nothing: no evidence of arrival either way).
    {"passivity_port_hmi", "writer", "ros_default", 1, "none", false},
    {"passivity_port_hmi", "writer", "sensor_data", 1, "none", false},
    {"passivity_port_hmi", "writer", "agents", 1, "none", false},
    {"passivity_port_hmi", "writer", "sensor_data_deadline_50ms", 1, "none", false},
};

TEST_F(Ros2NodeView, when_a_ros2_node_uses_rmw_qos_expect_the_matches_the_rxo_rules_predict) {
  std::set<std::string> seen;
  for (const Expect& x : kExpected) {
    const std::string id = std::string(x.key) + " " + x.endpoint + " " + x.profile;
    SCOPED_TRACE(id);
    YAML::Node row;
    for (const auto& r : view()["match"]) {
      if (r["key"].as<std::string>() == x.key && r["endpoint"].as<std::string>() == x.endpoint &&
          r["profile"].as<std::string>() == x.profile)
        row.reset(r);
    }
    ASSERT_TRUE(row.IsMap()) << "not in the view's matrix";
    seen.insert(id);
    EXPECT_EQ(row["matched"].as<int>(), x.matched);
    EXPECT_EQ(row["policy"].as<std::string>(), x.policy);
    const bool reader = std::string(x.endpoint) == "reader";
    if (reader) {
      if (x.samples) {
        EXPECT_GT(row["samples"].as<long>(), 0L) << "matched, but no sample arrived";
      } else {
        EXPECT_EQ(row["samples"].as<long>(), 0L);
      }
    } else {
      // The view writes only on a matched writer; a reliable one's samples are acknowledged.
      EXPECT_EQ(row["samples"].as<long>() > 0, x.matched > 0);
      EXPECT_EQ(row["acked"].as<std::string>(), x.samples ? "true" : "n/a");
    }
  }
  // The expectations cover the whole matrix the view measured.
  for (const auto& r : view()["match"]) {
    const std::string id = r["key"].as<std::string>() + " " + r["endpoint"].as<std::string>() +
                           " " + r["profile"].as<std::string>();
    EXPECT_TRUE(seen.count(id)) << id << " measured, not expected";
  }
}

}  // namespace
