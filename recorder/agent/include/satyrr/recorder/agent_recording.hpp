#pragma once
// An agent's own recording (`recording:` section, satyrr/agent/recording_config.hpp), into
// <dir>/<agent>-<UTC>-<session>. No participant and no reader of its own: the agent's DDS
// edge feeds it. The order (in agent::create_dds_entities):
//   1. AgentRecording(cfg, ...)            the folder (nothing if recording is off);
//   2. the edge makes its participant and calls open(participant): the bag, its topics with
//      the offered QoS of that participant's writer profiles; the edge then makes one
//      RecordTap per (topic, producer thread) on the Recorder open() returned (null: off),
//      and pushes every sample it publishes (loop, status thread) and takes (listeners);
//   3. start(): the writer thread (SCHED_OTHER), batches committed every batch_period_s.
// stop() after the edge has stopped publishing and its participant is gone (no tap pushes
// after that). A bag that cannot be opened is a warning and the agent runs on unrecorded; a
// full disk later stops the recording with a message, never the agent.
#include <cstdint>
#include <memory>
#include <string>

#include "satyrr/agent/recording_config.hpp"

namespace satyrr::dds {
class Participant;
}

namespace satyrr::recorder {

class Recorder;

class AgentRecording {
 public:
  AgentRecording(const agent::RecordingConfig& cfg, const std::string& agent_name,
                 std::uint64_t session_id);
  ~AgentRecording();
  AgentRecording(const AgentRecording&) = delete;
  AgentRecording& operator=(const AgentRecording&) = delete;

  // Set-up, once, with the agent's participant: the Recorder the edge's taps push into, or
  // nullptr (recording off, or the bag could not be opened: warning()).
  Recorder* open(dds::Participant& p);
  void start();  // after every tap exists

  bool recording() const { return recorder_ != nullptr; }
  const std::string& warning() const { return warning_; }  // why it is not recording (set-up)
  const std::string& bag_dir() const { return bag_dir_; }
  // Stops, writes <bag>/record_summary.yaml and returns a one-line report.
  std::string stop();

 private:
  agent::RecordingConfig cfg_;
  std::unique_ptr<Recorder> recorder_;
  std::string bag_dir_;
  std::string warning_;
  std::string stop_line_;
};

}  // namespace satyrr::recorder
