#pragma once
// The robot's plain copies of what arrives over DDS, as the DDS edge hands them to the loop
// through LatestSlots (trivially copyable, no DDS types in the loop): the newest
// TeleopCommand as a TeleopSetpoint with its arrival metadata, the newest OperatorControl,
// and the command session's newest OperatorControl arrival (the e-stop check-in).
#include <cstdint>

#include "satyrr/common/teleop_setpoint.hpp"
#include "satyrr/common/writer_id.hpp"

namespace satyrr::robot {

struct CommandSample {
  std::uint64_t session_id = 0;
  std::uint32_t seq = 0;
  std::int64_t sample_stamp_realtime_ns = 0;
  std::int64_t send_stamp_realtime_ns = 0;
  std::int64_t receive_stamp_realtime_ns = 0;  // DDS reception stamp (robot clock)
  std::int64_t receive_mono_ns = 0;
  WriterId writer;  // the DataWriter that wrote it
  TeleopSetpoint setpoint;
};

struct OperatorSample {
  std::uint64_t session_id = 0;
  bool estop = false;
  std::uint32_t estop_reset_count = 0;
  bool session_ended = false;
  std::uint32_t enable_count = 0;    // the operator's enables (a change within a session: one)
  WriterId writer;                   // the DataWriter that wrote it
  std::int64_t receive_mono_ns = 0;  // robot monotonic clock at the listener
};

// The e-stop check-in: the newest arrival of an OperatorControl of the session whose
// commands the loop uses (the DDS edge writes no other).
struct OperatorCheckin {
  std::uint64_t session_id = 0;
  std::int64_t receive_mono_ns = 0;
};

}  // namespace satyrr::robot
