#pragma once
// What `satyrr_bag replay` plays, computed from a bag's decoded samples (pure: no DDS, no
// clock). One HMI session's TeleopCommand stream (the first session with commands, or the
// one asked for) and its OperatorControl samples, as offsets from the replay's start: the
// start is the first recorded RobotState of the robot ready to be armed (BALANCING or a
// later state), so a fresh simulated robot, started and waited for until it is BALANCING,
// sees the same commands at the same time after it became ready. The recorded distance is
// the robot's position_m from that start to the last state while (or after) the commands ran.
#include <satyrr_msgs/OperatorControl.h>
#include <satyrr_msgs/RobotState.h>
#include <satyrr_msgs/TeleopCommand.h>

#include <cstdint>
#include <optional>
#include <satyrr_msgs/wire.hpp>
#include <string>
#include <vector>

namespace satyrr::recorder {

template <typename T>
struct Timed {
  std::int64_t t_ns = 0;  // the writer's source stamp (its send time); reception when absent
  T sample;
};

struct ReplayPlan {
  std::uint64_t recorded_session_id = 0;
  std::vector<wire::TeleopCommand> commands;
  std::vector<double> command_offsets_s;
  std::vector<wire::OperatorControl> operator_controls;
  std::vector<double> operator_offsets_s;
  bool has_distance = false;
  double recorded_distance_m = 0.0;  // robot position_m, start to end of the recording
  double duration_s = 0.0;           // last command's offset
};

// False and `error` when the bag has no commands (of that session) or no ready robot state.
bool make_replay_plan(const std::vector<Timed<wire::TeleopCommand>>& commands,
                      const std::vector<Timed<wire::OperatorControl>>& operator_controls,
                      const std::vector<Timed<wire::RobotState>>& states,
                      std::optional<std::uint64_t> session, ReplayPlan& plan, std::string& error);

// A fresh session's header: its own session id, seq from 1, stamps of now.
void restamp(wire::StreamHeader& h, std::uint64_t session_id, std::uint32_t seq,
             std::int64_t now_realtime_ns);

}  // namespace satyrr::recorder
