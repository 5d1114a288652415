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
  std::snprintf(b, sizeof b, "%s-%04d%02d%02dT%02d%02d%02dZ-%016llx", agent.c_str(),
                utc.tm_year + 1900, utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min,
                utc.tm_sec, static_cast<unsigned long long>(session));
  return b;
}

}  // namespace

AgentRecording::AgentRecording(const agent::RecordingConfig& cfg, const std::string& agent_name,
                               std::uint64_t session_id)
    : cfg_(cfg) {
  if (!cfg.enabled) return;
  cfg.validate();
  if (::mkdir(cfg.dir.c_str(), 0700) != 0 && errno != EEXIST) {
    warning_ = "recording off: " + cfg.dir + ": " + std::strerror(errno);
    return;
  }
  bag_dir_ = cfg.dir + "/" + bag_name(agent_name, session_id);
}

AgentRecording::~AgentRecording() { stop(); }

Recorder* AgentRecording::open(dds::Participant& p) {
  if (!cfg_.enabled || bag_dir_.empty() || recorder_) return recorder_.get();
  try {
    RecorderConfig rc;
    rc.bag.dir = bag_dir_;
    rc.bag.max_file_bytes = static_cast<std::uint64_t>(cfg_.max_file_mb * 1024.0 * 1024.0);
    rc.batch_period_s = cfg_.batch_period_s;
    recorder_ = std::make_unique<Recorder>(rc, project_bag_topics(p));
  } catch (const std::exception& e) {
    warning_ = std::string("recording off: ") + e.what();
    recorder_.reset();
  }
  return recorder_.get();
}

void AgentRecording::start() {
  if (recorder_) recorder_->start();
}

std::string AgentRecording::stop() {
  if (!recorder_) return warning_;
  if (!stop_line_.empty()) return stop_line_;
  recorder_->stop();
  const std::string summary = format_recorder_summary(*recorder_, "recording");
  std::ofstream(bag_dir_ + "/record_summary.yaml") << summary;
  std::uint64_t written = 0, dropped = 0;
  for (const auto& c : recorder_->counts()) {
    written += c.written;
    dropped += c.dropped_ring + c.dropped_write;
  }
  std::string line = "recording " + std::string(recorder_state_name(recorder_->state())) + ": " +
                     std::to_string(written) + " samples in " + bag_dir_ + ", " +
                     std::to_string(dropped) + " dropped";
  if (!recorder_->stop_message().empty()) line += " (" + recorder_->stop_message() + ")";
  // The Recorder stays (closed: a late push is counted, never a use after free); the next
  // stop() returns the same line.
  stop_line_ = line;
  return line;
}

}  // namespace satyrr::recorder
