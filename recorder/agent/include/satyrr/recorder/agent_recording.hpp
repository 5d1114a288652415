#pragma once
// An agent's own recording (`recording:` section, satyrr/agent/recording_config.hpp): a
// participant of its own (so its raw readers never share a topic with the agent's decoding
// ones), Recorder + DdsRecording as in satyrr_record, into <dir>/<agent>-<UTC>-<session>.
// Construct it inside agent::create_dds_entities (its Fast DDS threads then get the DDS
// threads' scheduling); the writer thread is SCHED_OTHER. The agent's loop does not take part.
// A bag that cannot be opened is a warning and the agent runs on unrecorded; a full disk
// later stops the recording with a message, never the agent.
#include <cstdint>
#include <memory>
#include <string>

#include "satyrr/agent/recording_config.hpp"
#include "satyrr/dds/dds_config.hpp"

namespace satyrr::dds {
class Participant;
}

namespace satyrr::recorder {

class Recorder;
class DdsRecording;

class AgentRecording {
 public:
  AgentRecording(const agent::RecordingConfig& cfg, const dds::DdsConfig& dds, const std::string& agent_name,
                 std::uint64_t session_id, int participant_id);
  ~AgentRecording();
  AgentRecording(const AgentRecording&) = delete;
  AgentRecording& operator=(const AgentRecording&) = delete;

  bool recording() const { return recorder_ != nullptr; }
  const std::string& warning() const { return warning_; }  // why it is not recording (set-up)
  const std::string& bag_dir() const { return bag_dir_; }
  // Stops (readers first), writes <bag>/record_summary.yaml and returns a one-line report.
  std::string stop();

 private:
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<Recorder> recorder_;
  std::unique_ptr<DdsRecording> subscription_;
  std::string bag_dir_;
  std::string warning_;
  std::string agent_name_;
};

}  // namespace satyrr::recorder
