#pragma once
// Real-time settings for the calling thread. Fast DDS 2.9.1 has no thread settings: its
// threads inherit the policy, priority and CPU mask of the thread that creates them. So the
// agents create every DDS entity on a set-up thread that first calls apply_dds_realtime()
// (SCHED_FIFO at realtime.dds_sched_fifo_priority, the process's CPU mask), and the loop
// thread calls apply_realtime() (SCHED_FIFO at realtime.sched_fifo_priority, above it, and
// realtime.cpu_affinity). Refusals are warnings, never aborts: a laptop without RT rights
// still runs, just with worse timing.
#include <string>
#include <vector>

#include "satyrr/common/realtime_config.hpp"

namespace satyrr {

// Applies `cfg` to the calling thread and process; returns the warnings (empty: all applied).
// Always sets the thread's timer slack to 1 ns.
std::vector<std::string> apply_realtime(const RealtimeConfig& cfg);

// The DDS set-up thread's settings (inherited by every thread Fast DDS creates from it):
// timer slack 1 ns, RLIMIT_RTTIME, SCHED_FIFO at cfg.dds_sched_fifo_priority when > 0; no
// CPU affinity (the process's mask) and no mlockall (the loop thread's apply_realtime does
// that for the whole process). Returns the warnings.
std::vector<std::string> apply_dds_realtime(const RealtimeConfig& cfg);

// RLIMIT_RTTIME's soft limit during set-up (satyrr/agent/dds_setup_thread.hpp); the hard
// limit always leaves room for it, so going up to it and back needs no privilege.
inline constexpr double kSetupRttimeLimitS = 10.0;

// Sets the process's RLIMIT_RTTIME: soft limit_s, hard 0.1 s above max(limit_s,
// kSetupRttimeLimitS), both capped at the current hard limit (which only a privileged
// process may raise). A refusal or a cap is a warning.
void set_rttime_limit(double limit_s, std::vector<std::string>& warnings);

}  // namespace satyrr
