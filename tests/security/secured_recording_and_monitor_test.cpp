// Issue 17 under DDS Security: certificates made by deploy/security/satyrr-pki in the test's
// temp folder (a lab CA; robot, hmi, monitor, recorder and replay identities). With security on:
//  - satyrr_record with its own "recorder" identity (--config recorder.yaml + --set) records a
//    secured loopback teleoperation: rows > 0 on the robot's and the HMI's topics, rows equal
//    to its received counts, nothing dropped; the same recorder without an identity records
//    nothing (negative control);
//  - satyrr_monitor with the "monitor" identity shows the robot's state: /snapshot.json
//    carries RobotState samples and the robot's safety state as it arms (TELEOPERATED);
//  - the HMI's own in-agent recording (on the agent's secured participant: no identity of
//    its own) holds every command it sent, from the first;
//  - satyrr_bag replay with its own "replay" identity plays that session into a fresh
//    secured simulated robot, which takes it as an operator session: it arms and drives the
//    recorded distance (within 2 %). (Replayed from the HMI's bag, not satyrr_record's: the
//    recorder joins a secured session only after its authentication handshakes, seconds in,
//    and misses the session's start with its arm request; the test prints how many.)
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <map>
#include <memory>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "satyrr/recorder/bag_reader.hpp"
#include "satyrr/testing/process.hpp"
#include "satyrr/topics/topic_table.hpp"

namespace {

using satyrr::testing::ChildProcess;

constexpr int kDomain = SATYRR_TEST_DOMAIN_ID;
constexpr int kReplayDomain = SATYRR_TEST_DOMAIN_ID + 1;
constexpr int kPort = 18000 + SATYRR_TEST_DOMAIN_ID;

void pki(const std::string& log_dir, const std::vector<std::string>& args) {
  std::vector<std::string> a = {SATYRR_PKI};
  a.insert(a.end(), args.begin(), args.end());
  ChildProcess p("/bin/bash", a, log_dir + "/pki");
  const auto rc = p.wait(60);
  ASSERT_TRUE(rc.has_value()) << "satyrr-pki did not finish";
  ASSERT_EQ(*rc, 0) << p.stderr_text();
}

// GET `path` from 127.0.0.1:kPort; the body ("" when the server does not answer).
std::string http_get(const std::string& path) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return "";
  timeval tv{2, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(kPort);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  std::string out;
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) {
    const std::string req =
        "GET " + path + " HTTP/1.0\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n";
    if (::send(fd, req.data(), req.size(), 0) == static_cast<ssize_t>(req.size())) {
      char buf[4096];
      ssize_t n;
      while ((n = ::recv(fd, buf, sizeof buf, 0)) > 0) out.append(buf, static_cast<std::size_t>(n));
    }
  }
  ::close(fd);
  const auto body = out.find("\r\n\r\n");
  return body == std::string::npos ? std::string() : out.substr(body + 4);
}

struct RobotShown {
  std::uint64_t samples = 0;
  std::string state;
};

RobotShown robot_in_snapshot(const std::string& json) {
  RobotShown r;
  std::smatch m;
  static const std::regex samples(
      "\"robot\":\\{\"stream\":\\{\"received\":(true|false),\"samples\":([0-9]+)");
  static const std::regex state("\"robot\":\\{.*?\"safety_state\":\"([A-Z_]+)\"");
  if (std::regex_search(json, m, samples)) r.samples = std::stoull(m[2].str());
  if (std::regex_search(json, m, state)) r.state = m[1].str();
  return r;
}

std::map<std::string, std::uint64_t> rows_per_topic(const std::string& bag) {
  satyrr::recorder::BagReader r;
  std::string error;
  EXPECT_TRUE(r.open(bag, error)) << error;
  std::map<std::string, std::uint64_t> n;
  for (const auto& t : r.topics()) n[t.name] = 0;
  EXPECT_TRUE(r.for_each(
      [&](const satyrr::recorder::BagMessage& m) {
        ++n[r.topics()[m.topic].name];
        return true;
      },
      error))
      << error;
  return n;
}

class SecuredObservability : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = satyrr::testing::make_temp_dir("secured_observability");
    const std::string lab = dir_ + "/lab";
    pki(dir_, {"-d", lab, "init"});
    for (const char* role : {"robot", "hmi", "monitor", "recorder", "replay"}) {
      pki(dir_, {"-d", lab, "host", role, "localhost"});
      pki(dir_, {"-d", lab, "export", role, "localhost", dir_ + "/" + role});
    }
  }
  static std::vector<std::string> secure(const std::string& role) {
    return {"--set", "security.enabled=true", "--set", "security.dir=" + dir_ + "/" + role};
  }
  static std::unique_ptr<ChildProcess> robot(int domain, const std::string& tag,
                                             double duration_s) {
    std::filesystem::create_directories(dir_ + "/" + tag);
    std::vector<std::string> a = {"-c",
                                  SATYRR_CONFIG_DIR "/robot.yaml",
                                  "--domain-id",
                                  std::to_string(domain),
                                  "-q",
                                  "--duration",
                                  std::to_string(duration_s),
                                  "--state-dir",
                                  dir_ + "/" + tag,
                                  "--summary-file",
                                  dir_ + "/" + tag + "_robot.yaml"};
    for (const auto& s : secure("robot")) a.push_back(s);
    return std::make_unique<ChildProcess>(SATYRR_ROBOT_AGENT, a, dir_ + "/" + tag + "_robot");
  }
  static std::unique_ptr<ChildProcess> recorder(const std::string& bag, const std::string& tag,
                                                bool secured) {
    std::vector<std::string> a = {"--out",          bag,
                                  "--profiles",     SATYRR_PROFILES_FILE,
                                  "--domain-id",    std::to_string(kDomain),
                                  "--summary-file", dir_ + "/" + tag + "_summary.yaml"};
    if (secured) {
      a.insert(a.end(), {"-c", SATYRR_CONFIG_DIR "/recorder.yaml"});
      for (const auto& s : secure("recorder")) a.push_back(s);
    }
    return std::make_unique<ChildProcess>(SATYRR_RECORD, a, dir_ + "/" + tag);
  }
  static std::string dir_;
};
std::string SecuredObservability::dir_;

TEST_F(SecuredObservability,
       recorder_monitor_and_replay_with_their_own_identities_see_and_drive_a_secured_session) {
  const std::string bag = dir_ + "/secured_bag";
  const std::string plain_bag = dir_ + "/plain_bag";
  auto rec = recorder(bag, "record", true);
  auto plain = recorder(plain_bag, "plain_record", false);
  std::vector<std::string> ma = {"-c",          SATYRR_CONFIG_DIR "/monitor.yaml",
                                 "--domain-id", std::to_string(kDomain),
                                 "--port",      std::to_string(kPort)};
  for (const auto& s : secure("monitor")) ma.push_back(s);
  ChildProcess monitor(SATYRR_MONITOR, ma, dir_ + "/monitor");
  auto r = robot(kDomain, "recorded", 20);
  std::vector<std::string> ha = {"-c",
                                 SATYRR_CONFIG_DIR "/hmi.yaml",
                                 "--domain-id",
                                 std::to_string(kDomain),
                                 "-q",
                                 "--duration",
                                 "17",
                                 "--summary-file",
                                 dir_ + "/recorded_hmi.yaml",
                                 "--set",
                                 "recording.enabled=true",
                                 "--set",
                                 "recording.dir=" + dir_ + "/hmi_bags"};
  for (const auto& s : secure("hmi")) ha.push_back(s);
  ChildProcess hmi(SATYRR_HMI_AGENT, ha, dir_ + "/recorded_hmi");

  // The monitor shows the robot's state as it arms: RobotState samples and TELEOPERATED.
  RobotShown shown;
  std::string last_json;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < give_up) {
    last_json = http_get("/snapshot.json");
    shown = robot_in_snapshot(last_json);
    if (shown.samples > 100 && shown.state == "TELEOPERATED") break;
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  EXPECT_GT(shown.samples, 100U) << last_json;
  EXPECT_EQ(shown.state, "TELEOPERATED") << last_json;

  const auto hrc = hmi.wait(40);
  const auto rrc = r->wait(40);
  ASSERT_TRUE(hrc && rrc);
  ASSERT_EQ(*hrc, 0) << hmi.stderr_text();
  ASSERT_EQ(*rrc, 0) << r->stderr_text();
  for (auto* p : {rec.get(), plain.get()}) p->signal(SIGINT);
  monitor.signal(SIGTERM);
  const auto rec_rc = rec->wait(30);
  const auto plain_rc = plain->wait(30);
  const auto mon_rc = monitor.wait(20);
  ASSERT_TRUE(rec_rc && plain_rc && mon_rc);
  ASSERT_EQ(*rec_rc, 0) << rec->stderr_text();
  ASSERT_EQ(*plain_rc, 0) << plain->stderr_text();
  EXPECT_EQ(*mon_rc, 0) << monitor.stderr_text();
  EXPECT_EQ(monitor.stderr_text().find("WARNING: no DDS Security"), std::string::npos)
      << monitor.stderr_text();

  // The secured recording: rows on both agents' streams, equal to its own counts, none dropped.
  const auto rows = rows_per_topic(bag);
  const YAML::Node s = YAML::LoadFile(dir_ + "/record_summary.yaml")["satyrr_record"];
  for (const auto& t : s["topics"]) {
    const std::string topic = t.first.as<std::string>();
    EXPECT_EQ(rows.at(topic), t.second["received"].as<std::uint64_t>()) << topic;
    EXPECT_EQ(t.second["dropped_ring"].as<std::uint64_t>() +
                  t.second["dropped_write"].as<std::uint64_t>(),
              0U)
        << topic;
  }
  EXPECT_GT(rows.at(satyrr::topics::dds_name(satyrr::topics::kTeleopCommand)), 5000U);
  EXPECT_GT(rows.at(satyrr::topics::dds_name(satyrr::topics::kRobotState)), 5000U);
  EXPECT_GT(rows.at(satyrr::topics::dds_name(satyrr::topics::kOperatorControl)), 0U);
  EXPECT_GT(rows.at(satyrr::topics::dds_name(satyrr::topics::kLinkStats)), 0U);
  // Without an identity the same recorder matched nothing on the secured domain.
  const auto plain_rows = rows_per_topic(plain_bag);
  for (const auto& [topic, n] : plain_rows) EXPECT_EQ(n, 0U) << "unsecured recorder got " << topic;

  // The HMI's own bag: every command it sent, from the first.
  const YAML::Node hs = YAML::LoadFile(dir_ + "/recorded_hmi.yaml")["hmi_agent"];
  std::string hmi_bag;
  for (const auto& e : std::filesystem::directory_iterator(dir_ + "/hmi_bags"))
    hmi_bag = e.path().string();
  ASSERT_FALSE(hmi_bag.empty()) << "the HMI left no bag";
  const auto hmi_rows = rows_per_topic(hmi_bag);
  const std::uint64_t sent = hs["commands"]["sent"].as<std::uint64_t>();
  EXPECT_EQ(hmi_rows.at(satyrr::topics::dds_name(satyrr::topics::kTeleopCommand)), sent);
  EXPECT_GT(hmi_rows.at(satyrr::topics::dds_name(satyrr::topics::kRobotState)), 5000U);
  std::printf(
      "secured session: the HMI sent %llu commands, its own bag holds %llu, satyrr_record got "
      "%llu\n",
      static_cast<unsigned long long>(sent),
      static_cast<unsigned long long>(
          hmi_rows.at(satyrr::topics::dds_name(satyrr::topics::kTeleopCommand))),
      static_cast<unsigned long long>(
          rows.at(satyrr::topics::dds_name(satyrr::topics::kTeleopCommand))));

  // Replay with its own identity into a fresh secured robot: an operator session it arms and
  // drives.
  auto fresh = robot(kReplayDomain, "replayed", 35);
  std::vector<std::string> pa = {"replay",
                                 hmi_bag,
                                 "--profiles",
                                 SATYRR_PROFILES_FILE,
                                 "--domain-id",
                                 std::to_string(kReplayDomain),
                                 "--summary-file",
                                 dir_ + "/replay.yaml",
                                 "--tail-s",
                                 "3",
                                 "-c",
                                 SATYRR_CONFIG_DIR "/replay.yaml"};
  for (const auto& x : secure("replay")) pa.push_back(x);
  ChildProcess replay(SATYRR_BAG, pa, dir_ + "/replay");
  const auto prc = replay.wait(80);
  ASSERT_TRUE(prc.has_value()) << "replay did not finish";
  ASSERT_EQ(*prc, 0) << replay.stdout_text() << replay.stderr_text();
  const YAML::Node rs = YAML::LoadFile(dir_ + "/replay.yaml")["satyrr_bag_replay"];
  const double recorded = rs["recorded_distance_m"].as<double>();
  const double replayed = rs["replayed_distance_m"].as<double>();
  EXPECT_GT(recorded, 3.8) << "the recorded drive did not reach the 4 m mark";
  EXPECT_NEAR(replayed, recorded, 0.02 * recorded) << replay.stdout_text();
  fresh->signal(SIGTERM);
  EXPECT_TRUE(fresh->wait(30).has_value());
}

}  // namespace
