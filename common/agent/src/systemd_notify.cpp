#include "satyrr/agent/systemd_notify.hpp"

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <utility>

namespace satyrr::agent {

std::int64_t parse_watchdog_usec(const char* watchdog_usec, const char* watchdog_pid, pid_t self) {
  if (watchdog_usec == nullptr || *watchdog_usec == '\0') return 0;
  if (watchdog_pid != nullptr && *watchdog_pid != '\0') {
    char* end = nullptr;
    errno = 0;
    const long long pid = std::strtoll(watchdog_pid, &end, 10);
    if (errno != 0 || *end != '\0' || pid != static_cast<long long>(self)) return 0;
  }
  char* end = nullptr;
  errno = 0;
  const long long usec = std::strtoll(watchdog_usec, &end, 10);
  if (errno != 0 || *end != '\0' || usec <= 0) return 0;
  return static_cast<std::int64_t>(usec);
}

SystemdNotifier SystemdNotifier::from_environment() {
  const char* socket = std::getenv("NOTIFY_SOCKET");
  std::string path = socket != nullptr ? socket : "";
  // Only AF_UNIX addresses ("/path" or "@abstract") are supported; anything else disables.
  if (!path.empty() && path[0] != '/' && path[0] != '@') path.clear();
  return SystemdNotifier(
      std::move(path),
      parse_watchdog_usec(std::getenv("WATCHDOG_USEC"), std::getenv("WATCHDOG_PID"), getpid()));
}

SystemdNotifier::SystemdNotifier(std::string socket_path, std::int64_t watchdog_interval_us)
    : socket_path_(std::move(socket_path)), watchdog_interval_us_(watchdog_interval_us) {
  if (socket_path_.size() >= sizeof(sockaddr_un::sun_path)) socket_path_.clear();
  if (enabled()) fd_.reset(socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0));
}

SystemdNotifier::SystemdNotifier(SystemdNotifier&& other) noexcept
    : socket_path_(std::move(other.socket_path_)),
      watchdog_interval_us_(other.watchdog_interval_us_),
      fd_(std::move(other.fd_)) {
  other.socket_path_.clear();
}

bool SystemdNotifier::status(std::string_view text) {
  std::string message = "STATUS=";
  for (char c : text) message.push_back(c == '\n' ? ' ' : c);
  return notify(message);
}

bool SystemdNotifier::notify(std::string_view message) {
  if (!enabled()) return true;
  if (!fd_.valid()) return false;
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::memcpy(addr.sun_path, socket_path_.data(), socket_path_.size());
  if (socket_path_[0] == '@') addr.sun_path[0] = '\0';  // abstract namespace
  const auto len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + socket_path_.size());
  const ssize_t sent = sendto(fd_.get(), message.data(), message.size(), MSG_NOSIGNAL,
                              reinterpret_cast<const sockaddr*>(&addr), len);
  return sent == static_cast<ssize_t>(message.size());
}

}  // namespace satyrr::agent
