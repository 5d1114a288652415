#pragma once
// What the lock-step chain puts in the wire headers where the agents' edges read a clock or
// DDS would name the writer: the sessions, the stamps (the time line's now) and the HMI's
// DataWriters as the robot's edge would see them.
#include <cstdint>
#include <satyrr_msgs/wire.hpp>

#include "satyrr/common/writer_id.hpp"

namespace satyrr::experiment {

inline constexpr std::uint64_t kHmiSessionId = 0xE1E1E1E1ULL;
inline constexpr std::uint64_t kRobotSessionId = 0xB0B0ULL;
inline constexpr std::uint8_t kHmiParticipantByte = 0xE1;  // the HMI participant's GUID prefix
inline constexpr std::uint8_t kCommandWriterEntity = 1;    // the TeleopCommand DataWriter
inline constexpr std::uint8_t kOperatorWriterEntity = 2;   // the OperatorControl DataWriter

inline WriterId hmi_writer(std::uint8_t entity) noexcept {
  WriterId w;
  w.guid[0] = kHmiParticipantByte;
  w.guid[15] = entity;
  return w;
}

// As agent::stamp_header, with the time line's now for the clock.
inline void stamp_lockstep_header(satyrr::wire::StreamHeader& h, std::uint64_t session,
                                  std::uint32_t seq, std::int64_t now_ns) noexcept {
  h.session_id(session);
  h.seq(seq);
  h.sample_stamp_realtime_ns(now_ns);
  h.send_stamp_realtime_ns(now_ns);
}

}  // namespace satyrr::experiment
