#include "satyrr/recorder/agent_recording.hpp"

#include <sys/stat.h>
#include <time.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "satyrr/dds/participant.hpp"
#include "satyrr/recorder/dds_recording.hpp"
#include "satyrr/recorder/recorder.hpp"
#include "satyrr/recorder/recorder_summary.hpp"

namespace satyrr::recorder {

namespace {

std::string bag_name(const std::string& agent, std::uint64_t session) {
  const time_t now = time(nullptr);
  tm utc{};
  gmtime_r(&now, &utc);
  char b[96];
  std::snprintf(b, sizeof b, "%s-%04d%02d%02dT%02d%02d%02dZ-%016llx", agent.c_str(), utc.tm_year + 1900, utc.tm_mon + 1,
                utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec, static_cast<unsigned long long>(session));
  return b;
}

}  // namespace

AgentRecording::AgentRecording(const agent::RecordingConfig& cfg, const dds::DdsConfig& dds, const std::string& agent_name,
                               std::uint64_t session_id, int participant_id)
    : agent_name_(agent_name) {
  if (!cfg.enabled) return;
  cfg.validate();
  if (::mkdir(cfg.dir.c_str(), 0700) != 0 && errno != EEXIST) {
    warning_ = "recording off: " + cfg.dir + ": " + std::strerror(errno);
    return;
  }
  bag_dir_ = cfg.dir + "/" + bag_name(agent_name, session_id);
  try {
    participant_ = std::make_unique<dds::Participant>(dds, agent_name + "_recorder", participant_id);
    RecorderConfig rc;
    rc.bag.dir = bag_dir_;
    rc.bag.max_file_bytes = static_cast<std::uint64_t>(cfg.max_file_mb * 1024.0 * 1024.0);
    rc.batch_period_s = cfg.batch_period_s;
    recorder_ = std::make_unique<Recorder>(rc, project_bag_topics(*participant_));
    subscription_ = std::make_unique<DdsRecording>(*participant_, *recorder_);
    recorder_->start();  // after every producer ring exists
  } catch (const std::exception& e) {
    warning_ = std::string("recording off: ") + e.what();
    participant_.reset();  // readers first
    subscription_.reset();
    recorder_.reset();
  }
}

AgentRecording::~AgentRecording() { stop(); }

std::string AgentRecording::stop() {
  if (!recorder_) return warning_;
  participant_.reset();  // readers first: no listener runs after this
  subscription_.reset();
  recorder_->stop();
  const std::string summary = format_recorder_summary(*recorder_, "recording");
  std::ofstream(bag_dir_ + "/record_summary.yaml") << summary;
  std::uint64_t written = 0, dropped = 0;
  for (const auto& c : recorder_->counts()) {
    written += c.written;
    dropped += c.dropped_ring + c.dropped_write;
  }
  std::string line = "recording " + std::string(recorder_state_name(recorder_->state())) + ": " +
                     std::to_string(written) + " samples in " + bag_dir_ + ", " + std::to_string(dropped) + " dropped";
  if (!recorder_->stop_message().empty()) line += " (" + recorder_->stop_message() + ")";
  recorder_.reset();
  return line;
}

}  // namespace satyrr::recorder
