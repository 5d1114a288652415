// sd_notify protocol: the datagrams an agent sends reach a socket bound where $NOTIFY_SOCKET
// points (path and abstract namespace), and everything is a no-op without it.
#include "satyrr/agent/systemd_notify.hpp"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

using satyrr::agent::LoopProgressGate;
using satyrr::agent::parse_watchdog_usec;
using satyrr::agent::SystemdNotifier;

// A datagram socket standing in for systemd's notification socket.
class FakeSystemd {
 public:
  explicit FakeSystemd(const std::string& name) : name_(name) {
    fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::memcpy(addr.sun_path, name.data(), name.size());
    if (name[0] == '@')
      addr.sun_path[0] = '\0';
    else
      unlink(name.c_str());
    const auto len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + name.size());
    bound_ = bind(fd_, reinterpret_cast<const sockaddr*>(&addr), len) == 0;
    timeval tv{1, 0};
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
  }
  ~FakeSystemd() {
    close(fd_);
    if (name_[0] != '@') unlink(name_.c_str());
  }
  bool bound() const { return bound_; }
  std::string receive() {
    char buf[512];
    const ssize_t n = recv(fd_, buf, sizeof(buf), 0);
    return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string("<nothing>");
  }

 private:
  std::string name_;
  int fd_;
  bool bound_ = false;
};

std::string temp_socket_path() {
  const char* tmp = std::getenv("TMPDIR");
  return std::string(tmp != nullptr ? tmp : "/tmp") + "/satyrr_notify_" + std::to_string(getpid());
}

TEST(SystemdNotify, when_notify_socket_is_a_path_expect_each_message_as_one_datagram) {
  FakeSystemd systemd(temp_socket_path());
  ASSERT_TRUE(systemd.bound());
  SystemdNotifier n(temp_socket_path(), 0);
  ASSERT_TRUE(n.enabled());
  EXPECT_TRUE(n.ready());
  EXPECT_TRUE(n.status("loop 833 Hz\nok"));
  EXPECT_TRUE(n.watchdog());
  EXPECT_TRUE(n.stopping());
  EXPECT_EQ(systemd.receive(), "READY=1");
  EXPECT_EQ(systemd.receive(), "STATUS=loop 833 Hz ok") << "a STATUS must stay on one line";
  EXPECT_EQ(systemd.receive(), "WATCHDOG=1");
  EXPECT_EQ(systemd.receive(), "STOPPING=1");
}

TEST(SystemdNotify, when_notify_socket_is_abstract_expect_messages_delivered) {
  const std::string name = "@satyrr_notify_test_" + std::to_string(getpid());
  FakeSystemd systemd(name);
  ASSERT_TRUE(systemd.bound());
  SystemdNotifier n(name, 0);
  EXPECT_TRUE(n.ready());
  EXPECT_EQ(systemd.receive(), "READY=1");
}

TEST(SystemdNotify, when_environment_names_socket_and_watchdog_expect_both_used) {
  FakeSystemd systemd(temp_socket_path());
  setenv("NOTIFY_SOCKET", temp_socket_path().c_str(), 1);
  setenv("WATCHDOG_USEC", "2000000", 1);
  setenv("WATCHDOG_PID", std::to_string(getpid()).c_str(), 1);
  auto n = SystemdNotifier::from_environment();
  unsetenv("NOTIFY_SOCKET");
  unsetenv("WATCHDOG_USEC");
  unsetenv("WATCHDOG_PID");
  EXPECT_EQ(n.watchdog_interval_us(), 2'000'000);
  EXPECT_TRUE(n.watchdog());
  EXPECT_EQ(systemd.receive(), "WATCHDOG=1");
}

TEST(SystemdNotify, when_notify_socket_unset_expect_disabled_no_op_that_succeeds) {
  unsetenv("NOTIFY_SOCKET");
  auto n = SystemdNotifier::from_environment();
  EXPECT_FALSE(n.enabled());
  EXPECT_TRUE(n.ready());
  EXPECT_TRUE(n.watchdog());
  EXPECT_EQ(n.watchdog_interval_us(), 0);
}

TEST(SystemdNotify, when_nobody_listens_expect_send_reported_as_failed) {
  SystemdNotifier n(temp_socket_path() + "_absent", 0);
  EXPECT_FALSE(n.ready());
}

TEST(SystemdNotify, watchdog_usec_applies_only_to_the_named_pid_and_valid_values) {
  EXPECT_EQ(parse_watchdog_usec("500000", nullptr, 42), 500000);
  EXPECT_EQ(parse_watchdog_usec("500000", "42", 42), 500000);
  EXPECT_EQ(parse_watchdog_usec("500000", "43", 42), 0) << "meant for another process";
  EXPECT_EQ(parse_watchdog_usec(nullptr, nullptr, 42), 0);
  EXPECT_EQ(parse_watchdog_usec("", nullptr, 42), 0);
  EXPECT_EQ(parse_watchdog_usec("5s", nullptr, 42), 0);
  EXPECT_EQ(parse_watchdog_usec("-1", nullptr, 42), 0);
  EXPECT_EQ(parse_watchdog_usec("100", "x", 42), 0);
}

TEST(SystemdNotify, when_loop_counter_stalls_expect_no_watchdog_kick) {
  LoopProgressGate gate;
  EXPECT_TRUE(gate.progressed(10));
  EXPECT_TRUE(gate.progressed(20));
  EXPECT_FALSE(gate.progressed(20)) << "a hung loop must stop the watchdog kicks";
  EXPECT_TRUE(gate.progressed(21));
}

}  // namespace
