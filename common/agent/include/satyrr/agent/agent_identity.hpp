#pragma once
// What every agent composes first: its session id (fresh at each start), its loop period
// and the two clocks' readings at start (monotonic for ages, realtime for summaries that
// other processes compare on one clock).
#include <cmath>
#include <cstdint>

#include "satyrr/agent/process.hpp"
#include "satyrr/common/clock.hpp"

namespace satyrr::agent {

struct AgentIdentity {
  std::uint64_t session_id = 0;
  std::int64_t period_ns = 0;
  std::int64_t start_mono_ns = 0;
  std::int64_t start_realtime_ns = 0;

  double period_s() const { return static_cast<double>(period_ns) * 1e-9; }
};

inline AgentIdentity make_agent_identity(double loop_rate_hz) {
  return AgentIdentity{new_session_id(),
                       static_cast<std::int64_t>(std::llround(1e9 / loop_rate_hz)), mono_now_ns(),
                       realtime_now_ns()};
}

}  // namespace satyrr::agent
