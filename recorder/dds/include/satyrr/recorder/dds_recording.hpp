#pragma once
// Recording from a DDS participant: one raw reader per project topic (project_topics.hpp),
// each listener copying samples into its own ring of a Recorder with their reception stamp
// (SampleInfo.reception_timestamp, CLOCK_REALTIME) and source stamp
// (SampleInfo.source_timestamp). Set-up may throw std::runtime_error (like Participant).
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "satyrr/dds/participant.hpp"
#include "satyrr/recorder/bag_metadata.hpp"
#include "satyrr/recorder/recorder.hpp"

namespace satyrr::recorder {

// The bag's topic list, with the offered QoS of the writers' profiles of `p`'s XML file.
std::vector<BagTopic> project_bag_topics(dds::Participant& p);

class DdsRecording {
 public:
  // Subscribes `rec` to every project topic on `p` (topic i of project_bag_topics is
  // recorder topic i). The listeners outlive the readers: destroy `p` first.
  DdsRecording(dds::Participant& p, Recorder& rec);
  ~DdsRecording();
  DdsRecording(const DdsRecording&) = delete;
  DdsRecording& operator=(const DdsRecording&) = delete;

  // Writers matched per topic (for "waiting for the agents" messages and tests).
  std::vector<int> matched_writers() const;

 private:
  struct Listener;
  std::vector<std::unique_ptr<Listener>> listeners_;
};

}  // namespace satyrr::recorder
