#pragma once
// The agents' live status line, composed to fit an 80-column terminal (the details are on
// the web monitor, satyrr_monitor, and in the exit summary). Plain function over plain
// parts (status thread; allocates).
//   robot TELEOPERATED (armed) v 0.75/0.80 h>r 0.0% 0.45ms r>h 0.1% 0.30ms INSECURE
// (h>r: the command link HMI -> robot, loss in the window and one-way p99; r>h: the state
// link; "-": not measured yet; "?" after it: the peer's LinkStats stopped arriving.)
// Kept whatever the length: who, the safety state, both directions' loss and the warnings;
// dropped first: the detail, then the latencies; the reason is shortened last ("~"), or
// left out when not one letter of it fits.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "satyrr/link/link_snapshot.hpp"

namespace satyrr::agent {

// One direction of the link as a status line shows it.
struct LinkBrief {
  bool known = false;  // a measurement of this direction is at hand
  double loss_percent_window = 0.0;
  bool one_way_valid = false;
  double one_way_p99_ms = 0.0;
  bool stale = false;  // the peer's LinkStats stopped arriving
};

LinkBrief brief_of(const link::LinkSnapshot& s);

struct StatusLineParts {
  std::string who;                    // "robot", "hmi"
  std::string state;                  // safety state name, or e.g. "LINK-DOWN"
  std::string reason;                 // safety reason name; empty: none shown
  std::string detail;                 // optional, e.g. "v 0.75/0.80"
  LinkBrief hmi_to_robot;             // command link (the robot's measurement)
  LinkBrief robot_to_hmi;             // state link (the HMI's measurement)
  std::vector<std::string> warnings;  // short words: "E-STOP", "INSECURE", "FAULTS 3", ...
};

inline constexpr std::size_t kStatusLineColumns = 79;  // an 80-column terminal, cursor included

std::string compose_status_line(const StatusLineParts& p, std::size_t columns = kStatusLineColumns);

// Compact warnings shared by both agents (empty string: nothing to warn about).
//   security: "INSECURE" (running without DDS Security where required), "AUTH-REF n"
//   (n peers refused authentication).
std::string security_warning(bool insecure, std::uint64_t unauthenticated_participants);
//   wire: "INCOMPAT hmi v2" for each alive peer of another wire major (given as "hmi v2"),
//   "UNDEC n": n samples could not be decoded.
std::string wire_warning(const std::vector<std::string>& incompatible_peers,
                         std::uint64_t undecodable_samples);

}  // namespace satyrr::agent
