#pragma once
// The agents' DDS threads at real-time priority below the loop's. Fast DDS 2.9.1 threads
// inherit the scheduling and CPU mask of the thread that creates them, so every DDS entity
// of an agent is created by create_dds_entities() on a short-lived set-up thread:
//   1. the thread takes realtime.dds_sched_fifo_priority (satyrr::apply_dds_realtime) and
//      the name "satyrr.dds" (Fast DDS 2.9.1 names no threads; Linux threads inherit the
//      creator's name, so /proc/PID/task/*/comm shows which threads are Fast DDS's);
//   2. `make` builds the participant, topics, writers and readers (receive, event and
//      shared-memory threads start here);
//   3. Fast DDS's log thread is started there too (satyrr::dds::start_log_thread), since it
//      would otherwise start on the first log entry, possibly inside a loop step;
//   4. the thread ends; what `make` threw is rethrown to the caller.
// RLIMIT_RTTIME (realtime.rttime_limit_s) guards a runaway real-time step, not set-up: `make`
// runs under satyrr::kSetupRttimeLimitS (10 s) instead (participant creation under DDS Security
// verifies certificates and signed documents and creates keys on this SCHED_FIFO thread; with the
// 0.5 s step limit a loaded host killed the HMI with SIGXCPU during it), and the configured
// limit is set again once the set-up thread has ended.
// Setup only.
#include <functional>
#include <string>
#include <vector>

#include "satyrr/common/realtime_config.hpp"

namespace satyrr::agent {

inline constexpr const char* kDdsThreadName = "satyrr.dds";

// Returns the warnings of applying the scheduling (refusals are warnings, as for the loop).
std::vector<std::string> create_dds_entities(const RealtimeConfig& rt,
                                             const std::function<void()>& make);

}  // namespace satyrr::agent
