#include "satyrr/recorder/replay_main.hpp"

#include <satyrr_msgs/OperatorControlPubSubTypes.h>
#include <satyrr_msgs/RobotStatePubSubTypes.h>
#include <satyrr_msgs/TeleopCommandPubSubTypes.h>
#include <time.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "satyrr/agent/process.hpp"
#include "satyrr/dds/participant.hpp"
#include "satyrr/dds/reader_endpoint.hpp"
#include "satyrr/dds/security_config.hpp"
#include "satyrr/recorder/bag_reader.hpp"
#include "satyrr/recorder/idl_schema.hpp"
#include "satyrr/recorder/replay_plan.hpp"
#include "satyrr/topics/topic_table.hpp"

namespace satyrr::recorder {

namespace msg = satyrr::wire;

namespace {

std::int64_t realtime_ns() {
  timespec t{};
  clock_gettime(CLOCK_REALTIME, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000LL + t.tv_nsec;
}

timespec mono_plus(const timespec& base, double offset_s) {
  const auto ns = static_cast<std::int64_t>(base.tv_sec) * 1'000'000'000LL + base.tv_nsec +
                  static_cast<std::int64_t>(offset_s * 1e9);
  return timespec{static_cast<time_t>(ns / 1'000'000'000LL),
                  static_cast<long>(ns % 1'000'000'000LL)};
}

// Decodes one topic's samples with the generated type of this build (the bag's type name
// must be this build's: a bag of another wire major is refused by name).
template <typename PubSubType>
bool load(const BagReader& bag, const std::string& topic,
          std::vector<Timed<typename PubSubType::type>>& out, std::string& error) {
  PubSubType t;
  std::size_t index = bag.topics().size();
  for (std::size_t i = 0; i < bag.topics().size(); ++i) {
    if (bag.topics()[i].name == topic) index = i;
  }
  if (index == bag.topics().size()) return true;  // not recorded: empty
  if (scoped_from_resource(bag.topics()[index].type) != t.getName()) {
    error = topic + " was recorded as " + bag.topics()[index].type + ", this build speaks " +
            t.getName();
    return false;
  }
  return bag.for_each(
      [&](const BagMessage& m) {
        if (m.topic != index) return true;
        eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(m.size));
        std::memcpy(payload.data, m.data, m.size);
        payload.length = static_cast<std::uint32_t>(m.size);
        Timed<typename PubSubType::type> s;
        s.t_ns = m.source_stamp_ns != 0 ? m.source_stamp_ns : m.recv_stamp_ns;
        if (t.deserialize(&payload, &s.sample)) out.push_back(s);
        return true;
      },
      error);
}

struct LatestState {
  std::mutex mutex;
  bool seen = false;
  msg::RobotState state;
};

bool valid_robot(const std::string& robot, std::string& error) {
  if (topics::valid_robot_name(robot)) return true;
  error = "--robot '" + robot + "' is not a ROS 2 name token ([a-z][a-z0-9_]*)";
  return false;
}

}  // namespace

void add_replay_options(CLI::App& app, ReplayOptions& o) {
  app.add_option("BAG", o.bag, "bag folder or .db3 file")->required();
  app.add_option("--profiles", o.profiles_file, "Fast DDS XML profiles file")
      ->check(CLI::ExistingFile);
  app.add_option("--profile", o.profile,
                 "participant profile: satyrr_loopback* only (this host's simulated robot)");
  app.add_option("--domain-id", o.domain_id, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--robot", o.robot,
                 "the recorded robot whose commands to replay, to the robot of that name "
                 "(default: the bag's only robot)");
  app.add_option("--session", o.session_id,
                 "the recorded HMI session to replay (default: the first)");
  app.add_option("--wait-s", o.wait_s, "wait this long for a robot ready to arm")
      ->check(CLI::Range(0.1, 3600.0));
  app.add_option("--tail-s", o.tail_s, "observe the robot this long after the last command")
      ->check(CLI::Range(0.0, 600.0));
  app.add_option("--summary-file", o.summary_file, "also write the summary (YAML) here");
  app.add_option("-c,--config", o.config_file,
                 "YAML file with a security: section (DDS Security identity)")
      ->check(CLI::ExistingFile);
  app.add_option("--set", o.overrides,
                 "override a key of --config, e.g. security.dir=/etc/satyrr/replay-security");
}

int replay_main(const ReplayOptions& o) {
  if (o.profile.rfind("satyrr_loopback", 0) != 0) {
    std::cerr << "satyrr_bag replay: refused on profile " << o.profile
              << ": replay drives a simulated robot only, and neither the hello topic nor "
                 "RobotState says "
                 "which backend a robot runs, so it runs on a loopback profile (satyrr_loopback*, "
                 "this host) only\n";
    return 2;
  }
  BagReader bag;
  std::string error;
  std::vector<Timed<msg::TeleopCommand>> commands;
  std::vector<Timed<msg::OperatorControl>> ops;
  std::vector<Timed<msg::RobotState>> states;
  ReplayPlan plan;
  std::string robot = o.robot;
  if (bag.open(o.bag, error) && robot.empty()) {
    // The robots whose commands the bag holds: one is replayed without asking.
    std::vector<std::string> robots;
    for (const auto& t : bag.topics()) {
      const std::string r = topics::robot_of(topics::kTeleopCommand, t.name);
      if (!r.empty() && std::find(robots.begin(), robots.end(), r) == robots.end())
        robots.push_back(r);
    }
    if (robots.size() == 1) robot = robots.front();
    if (robots.size() > 1) {
      error = "the bag holds the commands of " + std::to_string(robots.size()) +
              " robots: name one with --robot";
    }
    if (robots.empty()) error = "the bag holds no TeleopCommand";
  }
  if (!error.empty() || !valid_robot(robot, error) ||
      !load<msg::TeleopCommandPubSubType>(bag, topics::dds_name(topics::kTeleopCommand, robot),
                                          commands, error) ||
      !load<msg::OperatorControlPubSubType>(bag, topics::dds_name(topics::kOperatorControl, robot),
                                            ops, error) ||
      !load<msg::RobotStatePubSubType>(bag, topics::dds_name(topics::kRobotState, robot), states,
                                       error) ||
      !make_replay_plan(commands, ops, states,
                        o.session_id ? std::optional<std::uint64_t>(o.session_id) : std::nullopt,
                        plan, error)) {
    std::cerr << "satyrr_bag replay: " << o.bag << ": " << error << "\n";
    return 1;
  }

  LatestState latest;
  // Declared before the participant, so every return destroys the participant (its readers)
  // first: the listener outlives the reader.
  std::unique_ptr<dds::ReaderEndpoint<msg::RobotStatePubSubType>> state_reader;
  std::unique_ptr<dds::Participant> p;
  eprosima::fastdds::dds::DataWriter* cmd_writer = nullptr;
  eprosima::fastdds::dds::DataWriter* op_writer = nullptr;
  try {
    dds::DdsConfig cfg;
    cfg.profiles_file = o.profiles_file;
    cfg.participant_profile = o.profile;
    cfg.domain_id = o.domain_id;
    cfg.robot_name = robot;  // the recorded robot's name: its simulated twin on this host
    if (!o.config_file.empty())
      cfg.security = dds::load_security_config_file(o.config_file, o.overrides);
    if (o.config_file.empty() && !o.overrides.empty())
      throw std::runtime_error("--set needs --config");
    p = std::make_unique<dds::Participant>(cfg, "satyrr_bag_replay", 7);
    cmd_writer = p->writer<msg::TeleopCommandPubSubType>(topics::kTeleopCommand);
    op_writer = p->writer<msg::OperatorControlPubSubType>(topics::kOperatorControl);
    state_reader = std::make_unique<dds::ReaderEndpoint<msg::RobotStatePubSubType>>(
        *p, topics::kRobotState, [&latest](const dds::Received<msg::RobotState>& r) {
          std::lock_guard<std::mutex> lock(latest.mutex);
          latest.state = r.sample;
          latest.seen = true;
        });
  } catch (const std::exception& e) {
    std::cerr << "satyrr_bag replay: " << e.what() << "\n";
    return 1;
  }
  const auto robot_ready = [&latest](double* position_m) {
    std::lock_guard<std::mutex> lock(latest.mutex);
    if (position_m) *position_m = latest.state.position_m();
    return latest.seen && latest.state.safety_state() == msg::SAFETY_STATE_BALANCING &&
           latest.state.controller_session_id() == 0;
  };
  std::cerr << "satyrr_bag replay: " << plan.commands.size() << " commands of session "
            << plan.recorded_session_id << " (" << plan.duration_s
            << " s); waiting for a simulated robot ready to arm\n";
  double start_m = 0.0;
  const auto wait_until =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(o.wait_s);
  while (!robot_ready(&start_m)) {
    if (std::chrono::steady_clock::now() > wait_until) {
      std::cerr << "satyrr_bag replay: no robot ready to arm (BALANCING, no controller) within "
                << o.wait_s << " s\n";
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }

  const std::uint64_t session = agent::new_session_id();
  std::uint32_t cmd_seq = 0;
  std::uint32_t op_seq = 0;
  const auto send_op = [&](msg::OperatorControl oc) {
    restamp(oc.header(), session, ++op_seq, realtime_ns());
    op_writer->write(&oc);
  };
  if (plan.operator_controls.empty() || plan.operator_offsets_s.front() > 0.0)
    send_op(msg::OperatorControl{});
  timespec base{};
  clock_gettime(CLOCK_MONOTONIC, &base);
  std::size_t next_op = 0;
  for (std::size_t i = 0; i < plan.commands.size(); ++i) {
    while (next_op < plan.operator_controls.size() &&
           plan.operator_offsets_s[next_op] <= plan.command_offsets_s[i]) {
      send_op(plan.operator_controls[next_op++]);
    }
    const timespec at = mono_plus(base, plan.command_offsets_s[i]);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &at, nullptr) == EINTR) {
    }
    msg::TeleopCommand c = plan.commands[i];
    restamp(c.header(), session, ++cmd_seq, realtime_ns());
    cmd_writer->write(&c);
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(o.tail_s));
  double end_m = start_m;
  robot_ready(&end_m);
  msg::OperatorControl bye;
  bye.session_ended(true);
  send_op(bye);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  p.reset();  // the readers go first: the listener must outlive them
  state_reader.reset();

  std::ostringstream s;
  s << "satyrr_bag_replay:\n  bag: \"" << o.bag
    << "\"\n  recorded_session_id: " << plan.recorded_session_id << "\n  session_id: " << session
    << "\n  commands_sent: " << cmd_seq << "\n  operator_controls_sent: " << op_seq
    << "\n  duration_s: " << plan.duration_s
    << "\n  recorded_distance_m: " << plan.recorded_distance_m
    << "\n  replayed_distance_m: " << (end_m - start_m) << "\n";
  std::cout << s.str();
  if (!o.summary_file.empty()) std::ofstream(o.summary_file) << s.str();
  return 0;
}

}  // namespace satyrr::recorder
