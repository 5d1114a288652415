#pragma once
// Real-time settings for the calling thread (the loop thread only: Fast DDS 2.9.1 threads
// inherit the policy of the thread that creates them, so DDS entities are created first on
// a normal thread). Refusals are warnings, never aborts: a laptop without RT rights still
// runs, just with worse timing.
#include <string>
#include <vector>

#include "satyrr/common/realtime_config.hpp"

namespace satyrr {

// Applies `cfg` to the calling thread and process; returns the warnings (empty: all applied).
// Always sets the thread's timer slack to 1 ns.
std::vector<std::string> apply_realtime(const RealtimeConfig& cfg);

}  // namespace satyrr
