#pragma once
// satyrr_monitor's DDS edge: a subscribe-only participant. It reads RobotState, TeleopCommand,
// HmiState and both sides' LinkStats, decodes each sample with the generated types into the
// plain MonitorSnapshot views on the DDS listener threads, and creates no DataWriter at all
// (under DDS Security it runs as the "monitor" identity, whose permissions grant no publish).
// Off the real-time path: a mutex guards the views (the agents' loops never touch this).
#include <satyrr_msgs/HmiStatePubSubTypes.h>
#include <satyrr_msgs/LinkStatsPubSubTypes.h>
#include <satyrr_msgs/RobotStatePubSubTypes.h>
#include <satyrr_msgs/TeleopCommandPubSubTypes.h>

#include <cstdint>
#include <memory>
#include <mutex>
#include <satyrr_msgs/wire.hpp>

#include "satyrr/dds/dds_config.hpp"
#include "satyrr/dds/participant.hpp"
#include "satyrr/dds/reader_endpoint.hpp"
#include "satyrr/monitor/monitor_snapshot.hpp"

namespace satyrr::monitor {

// The monitor's fixed participant id (ports): robot 0, HMI 1, tests' observers 5-7.
inline constexpr int kMonitorParticipantId = 4;

class MonitorDdsEdge {
 public:
  explicit MonitorDdsEdge(const dds::DdsConfig& dds);
  ~MonitorDdsEdge();
  MonitorDdsEdge(const MonitorDdsEdge&) = delete;
  MonitorDdsEdge& operator=(const MonitorDdsEdge&) = delete;

  // The views now (ages computed against `now_mono_ns`), `t_s` from `start_mono_ns`.
  MonitorSnapshot snapshot(std::int64_t now_mono_ns, std::int64_t start_mono_ns) const;
  // DataWriters this participant has (0 by construction; checked by a test).
  std::size_t writer_count() const;
  std::size_t reader_count() const;

 private:
  void on_robot_state(const dds::Received<satyrr::wire::RobotState>& r);
  void on_command(const dds::Received<satyrr::wire::TeleopCommand>& r);
  void on_hmi_state(const dds::Received<satyrr::wire::HmiState>& r);
  void on_link_stats(const dds::Received<satyrr::wire::LinkStats>& r);

  struct Arrival {
    std::uint64_t samples = 0;
    std::int64_t last_mono_ns = 0;
  };
  mutable std::mutex mu_;
  MonitorSnapshot views_;
  Arrival robot_rx_, command_rx_, hmi_rx_, link_command_rx_, link_state_rx_;

  std::unique_ptr<dds::Participant> dds_;
  std::unique_ptr<dds::ReaderEndpoint<satyrr::wire::RobotStatePubSubType>> state_reader_;
  std::unique_ptr<dds::ReaderEndpoint<satyrr::wire::TeleopCommandPubSubType>> command_reader_;
  std::unique_ptr<dds::ReaderEndpoint<satyrr::wire::HmiStatePubSubType>> hmi_reader_;
  std::unique_ptr<dds::ReaderEndpoint<satyrr::wire::LinkStatsPubSubType>> link_reader_;
};

}  // namespace satyrr::monitor
