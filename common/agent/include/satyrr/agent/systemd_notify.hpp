#pragma once
// systemd service notifications (sd_notify(3) protocol, implemented directly): one datagram
// per message, "KEY=VALUE" lines, sent to the AF_UNIX socket named by $NOTIFY_SOCKET (a path,
// or "@name" for the abstract namespace). With Type=notify systemd waits for READY=1 before
// the unit counts as started; with WatchdogSec=, WATCHDOG=1 must arrive at least every
// $WATCHDOG_USEC or systemd kills and (Restart=on-failure) restarts the service.
// Every call is a no-op returning true when $NOTIFY_SOCKET is unset (run from a shell, tests).
// Not for the loop thread: each message is a system call. Call from setup and the status thread.
#include <sys/types.h>

#include <cstdint>
#include <string>
#include <string_view>

#include "satyrr/common/unique_fd.hpp"

namespace satyrr::agent {

class SystemdNotifier {
 public:
  // Reads NOTIFY_SOCKET, WATCHDOG_USEC and WATCHDOG_PID.
  static SystemdNotifier from_environment();
  // Empty socket_path: disabled. watchdog_interval_us 0: no watchdog requested.
  explicit SystemdNotifier(std::string socket_path, std::int64_t watchdog_interval_us = 0);
  SystemdNotifier(SystemdNotifier&& other) noexcept;
  SystemdNotifier& operator=(SystemdNotifier&&) = delete;
  SystemdNotifier(const SystemdNotifier&) = delete;
  SystemdNotifier& operator=(const SystemdNotifier&) = delete;

  bool enabled() const { return !socket_path_.empty(); }
  // The watchdog period systemd asked for (WatchdogSec=), 0 when none. Kick at half of it.
  std::int64_t watchdog_interval_us() const { return watchdog_interval_us_; }

  bool ready() { return notify("READY=1"); }        // after setup, once the loop runs
  bool watchdog() { return notify("WATCHDOG=1"); }  // only while the loop makes progress
  bool stopping() { return notify("STOPPING=1"); }  // when shutdown begins
  bool status(std::string_view text);               // STATUS=<one line>, shown by systemctl status
  // Sends `message` as one datagram; false when sending failed (errno kept), true when disabled.
  bool notify(std::string_view message);

 private:
  std::string socket_path_;
  std::int64_t watchdog_interval_us_;
  UniqueFd fd_;
};

// $WATCHDOG_USEC applies to this process when $WATCHDOG_PID is unset or equals `self`
// (sd_watchdog_enabled(3)); returns the interval in µs, 0 when absent, malformed or not ours.
std::int64_t parse_watchdog_usec(const char* watchdog_usec, const char* watchdog_pid, pid_t self);

// Decides, on the status thread, whether to kick the watchdog: only when the loop thread's
// cycle counter has advanced since the previous call, so a hung loop stops the kicks and
// systemd restarts the agent.
class LoopProgressGate {
 public:
  bool progressed(std::uint64_t loop_cycles) {
    const bool moved = loop_cycles != last_cycles_;
    last_cycles_ = loop_cycles;
    return moved;
  }

 private:
  std::uint64_t last_cycles_ = 0;
};

}  // namespace satyrr::agent
