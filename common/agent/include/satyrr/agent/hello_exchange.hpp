#pragma once
// The hello topic (topics::kHello, idl/Hello.idl, never versioned): this agent announces
// its role, wire protocol (satyrr::kWireMajor/kWireMinor of the build) and software version
// once at setup (reliable, transient-local: later peers get it too) and reads every other
// agent's into a peers::PeerTable. Peers of another protocol major cannot exchange a sample
// with this agent (the major is in every versioned type's name); the hello is how the
// agent can still name them (status line, summary) and how the robot refuses to arm while
// the only HMIs it sees are incompatible.
//
// Threads: the DDS listener thread updates the table (under a lock, never in a loop step);
// the status thread reads snapshots; the loop thread reads only_incompatible_watched()
// (an atomic).
#include <satyrr_hello/Hello.h>
#include <satyrr_hello/HelloPubSubTypes.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "satyrr/common/sample_sink.hpp"
#include "satyrr/dds/participant.hpp"
#include "satyrr/peers/peer_table.hpp"

namespace satyrr::agent {

// This build's software version (the project's version).
const char* software_version() noexcept;

class HelloExchange {
 public:
  // Setup only (throws like dds::Participant). Publishes this agent's hello. `watch_role`:
  // the role whose compatibility only_incompatible_watched() reports (the robot: "hmi").
  // `sink` (the agent's own recording, or null; it outlives the participant) gets this
  // agent's hello and every peer's.
  HelloExchange(dds::Participant& p, std::string_view role, std::string_view watch_role,
                std::uint64_t session_id, std::int64_t start_realtime_ns,
                SampleSink<satyrr::hello::ProtocolHello>* sink = nullptr);
  ~HelloExchange();
  HelloExchange(const HelloExchange&) = delete;
  HelloExchange& operator=(const HelloExchange&) = delete;

  // Status thread: a copy of the table.
  peers::PeerTable peers() const;
  // Loop thread (lock-free): peers of the watched role were seen and none alive is
  // compatible (PeerTable::only_incompatible).
  bool only_incompatible_watched() const noexcept {
    return only_incompatible_.load(std::memory_order_relaxed);
  }
  std::uint64_t hellos_received() const noexcept { return hellos_.load(std::memory_order_relaxed); }

 private:
  class Listener;
  void on_hello(const satyrr::hello::ProtocolHello& m,
                const eprosima::fastrtps::rtps::InstanceHandle_t& writer);
  void on_writer_gone(const eprosima::fastrtps::rtps::InstanceHandle_t& writer);

  std::string watch_role_;
  mutable std::mutex mutex_;
  peers::PeerTable table_;
  // The hello writer of each peer (publication handle -> session): its unmatching (the peer
  // left, or its participant was lost) marks the peer gone.
  std::vector<std::pair<eprosima::fastrtps::rtps::InstanceHandle_t, std::uint64_t>> writers_;
  std::atomic<bool> only_incompatible_{false};
  std::atomic<std::uint64_t> hellos_{0};
  eprosima::fastrtps::rtps::GuidPrefix_t own_prefix_;
  SampleSink<satyrr::hello::ProtocolHello>* sink_ =
      nullptr;  // own hello (set-up), then the listener's
  std::unique_ptr<Listener> listener_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace satyrr::agent
