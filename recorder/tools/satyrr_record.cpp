// satyrr_record: records every project topic (idl/) of a DDS domain into a bag (rosbag2
// sqlite3 layout, recorder/bag/include/satyrr/recorder/bag_writer.hpp) until SIGINT/SIGTERM
// or --duration. Thin main: options, the participant, Recorder + DdsRecording, the summary.
// DDS Security: --config FILE (deploy/config/recorder.yaml: a `security:` section as the
// agents have it, the "recorder" identity of deploy/security/satyrr-pki: subscribe-only,
// every topic), with --set overrides.
// Exit: 0 recorded and closed, 1 set-up error, 2 bad command line, 3 recording stopped
// early (full disk or write error; the bag holds every batch committed before).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "satyrr/agent/process.hpp"
#include "satyrr/dds/participant.hpp"
#include "satyrr/dds/security_config.hpp"
#include "satyrr/recorder/dds_recording.hpp"
#include "satyrr/recorder/recorder.hpp"
#include "satyrr/recorder/recorder_summary.hpp"
#include "satyrr/topics/topic.hpp"

int main(int argc, char** argv) {
  satyrr::agent::block_shutdown_signals();
  CLI::App app{"satyrr_record: record every SATYRR topic into a bag (rosbag2 sqlite3 layout)"};
  std::string out;
  std::string profiles = "/etc/satyrr/dds/satyrr_profiles.xml";
  std::string profile = "satyrr_loopback";
  int domain_id = 0;
  double duration_s = 0.0;
  double max_file_mb = 256.0;
  double batch_period_s = 0.1;
  std::string summary_file;
  std::string config_file;
  std::vector<std::string> overrides;
  app.add_option("-o,--out", out, "the bag folder to create (must not exist)")->required();
  app.add_option("--profiles", profiles, "Fast DDS XML profiles file")->check(CLI::ExistingFile);
  app.add_option("--profile", profile, "participant profile");
  app.add_option("-c,--config", config_file,
                 "YAML file with a security: section (DDS Security identity)")
      ->check(CLI::ExistingFile);
  app.add_option("--set", overrides,
                 "override a key of --config, e.g. security.dir=/etc/satyrr/recorder-security");
  app.add_option("--domain-id", domain_id, "DDS domain id")->check(CLI::Range(0, 232));
  std::string robot{satyrr::topics::kDefaultRobotName};
  app.add_option("--robot", robot, "the robot whose topics to record (its dds.robot_name)")
      ->check([](const std::string& n) {
        return satyrr::topics::valid_robot_name(n)
                   ? std::string()
                   : "'" + n + "' is not a ROS 2 name token ([a-z][a-z0-9_]*)";
      });
  app.add_option("--duration", duration_s, "seconds to record (0: until SIGINT/SIGTERM)")
      ->check(CLI::Range(0.0, 1e7));
  app.add_option("--max-file-mb", max_file_mb, "start a new .db3 file once one is this big")
      ->check(CLI::Range(0.01, 1e6));
  app.add_option("--batch-period-s", batch_period_s, "commit a transaction this often")
      ->check(CLI::Range(0.001, 10.0));
  app.add_option("--summary-file", summary_file, "also write the summary (YAML) here");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : satyrr::agent::kExitConfigError;
  }

  std::unique_ptr<satyrr::dds::Participant> participant;
  std::unique_ptr<satyrr::recorder::Recorder> rec;
  std::unique_ptr<satyrr::recorder::DdsRecording> sub;
  try {
    satyrr::dds::DdsConfig cfg;
    cfg.profiles_file = profiles;
    cfg.participant_profile = profile;
    cfg.domain_id = domain_id;
    cfg.robot_name = robot;
    if (!config_file.empty())
      cfg.security = satyrr::dds::load_security_config_file(config_file, overrides);
    if (config_file.empty() && !overrides.empty()) throw std::runtime_error("--set needs --config");
    if (!cfg.security.enabled)
      std::cerr << "satyrr_record: no DDS Security (a secured domain records nothing)\n";
    participant = std::make_unique<satyrr::dds::Participant>(cfg, "satyrr_record", 6);
    satyrr::recorder::RecorderConfig rc;
    rc.bag.dir = out;
    rc.bag.max_file_bytes = static_cast<std::uint64_t>(max_file_mb * 1024.0 * 1024.0);
    rc.batch_period_s = batch_period_s;
    rec = std::make_unique<satyrr::recorder::Recorder>(
        rc, satyrr::recorder::project_bag_topics(*participant));
    sub = std::make_unique<satyrr::recorder::DdsRecording>(*participant, *rec);
    rec->start();  // after every producer ring exists (samples arriving meanwhile wait in them)
  } catch (const std::exception& e) {
    std::cerr << "satyrr_record: " << e.what() << "\n";
    participant.reset();
    return satyrr::agent::kExitRuntimeError;
  }
  std::cerr << "satyrr_record: recording domain " << domain_id << " into " << out << "\n";

  const auto start = std::chrono::steady_clock::now();
  while (true) {
    if (satyrr::agent::wait_for_shutdown_signal(100) != 0) break;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (duration_s > 0.0 && elapsed >= duration_s) break;
  }
  participant.reset();  // no more samples: the readers go first
  rec->stop();
  const std::string summary = satyrr::recorder::format_recorder_summary(*rec, "satyrr_record");
  std::cout << summary;
  if (!summary_file.empty()) std::ofstream(summary_file) << summary;
  return rec->state() == satyrr::recorder::RecorderState::closed ? 0 : 3;
}
