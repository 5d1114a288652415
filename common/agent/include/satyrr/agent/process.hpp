#pragma once
// Process-level helpers shared by both agents' mains: exit codes, signals, session ids.
#include <cstdint>

namespace satyrr::agent {

// Exit codes of both agents (documented in README.md).
enum ExitCode : int {
  kExitOk = 0,            // clean shutdown (duration reached, SIGINT or SIGTERM)
  kExitRuntimeError = 1,  // setup failed after the config was accepted (DDS, devices)
  kExitConfigError = 2,   // command line or config rejected; no DDS entity was created
  kExitSafetyStop = 3,    // ran, but ended in a fault state the operator must look at
};

// Blocks SIGINT, SIGTERM and SIGHUP in the calling thread; call first thing in main so every
// thread created later (Fast DDS's too) inherits the mask and only wait_for_shutdown_signal
// sees them.
void block_shutdown_signals();

// Waits up to timeout_ms for a shutdown signal; returns the signal number or 0 on timeout.
int wait_for_shutdown_signal(int timeout_ms);

// Random, non-zero 64-bit id for this process's streams.
std::uint64_t new_session_id();

}  // namespace satyrr::agent
