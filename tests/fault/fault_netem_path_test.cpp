// The fault suite's netem path on real packets (the whole suite cannot use it on this
// kernel, which has no sch_netem): a NetnsPair, the suite's own netem command for its loss
// and delay scenarios on the HMI's veth end, and a low-rate UDP probe stream (200 Hz, each
// datagram carrying its send time) from the HMI namespace to the robot's, one-way from the
// kernel's reception stamp (SO_TIMESTAMPNS).
// Run by tests/uml/run_netem_test.sh: directly where the kernel has netem, otherwise inside
// the user-mode-linux guest; there SATYRR_REQUIRE_NETEM=1 turns "no netem" into a failure.
#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sched.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "command.hpp"
#include "netem.hpp"
#include "netns_pair.hpp"
#include "scenario.hpp"
#include "scenario_checks.hpp"
#include "scenario_run.hpp"

namespace {

using namespace satyrr::fault;

constexpr int kProbes = 600;
constexpr auto kProbePeriod = std::chrono::milliseconds(5);
constexpr std::uint16_t kPort = 17999;

bool netem_required() { return std::getenv("SATYRR_REQUIRE_NETEM") != nullptr; }

std::int64_t realtime_ns() {
  timespec t{};
  clock_gettime(CLOCK_REALTIME, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

// A UDP socket created inside network namespace `ns` (a socket stays in the namespace it
// was created in; the calling thread switches there and back).
int udp_socket_in(const std::string& ns) {
  const int self = open("/proc/self/ns/net", O_RDONLY | O_CLOEXEC);
  const int target = open(("/run/netns/" + ns).c_str(), O_RDONLY | O_CLOEXEC);
  if (self < 0 || target < 0 || setns(target, CLONE_NEWNET) != 0)
    throw std::runtime_error("setns " + ns + " failed");
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  const bool back = setns(self, CLONE_NEWNET) == 0;
  close(self);
  close(target);
  if (fd < 0 || !back) throw std::runtime_error("socket in " + ns + " failed");
  return fd;
}

sockaddr_in address(const char* ip) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(kPort);
  inet_pton(AF_INET, ip, &a.sin_addr);
  return a;
}

struct ProbeResult {
  int sent = 0;
  std::vector<double> one_way_ms;  // of the datagrams that arrived
};

// `count` datagrams hmi -> robot at 200 Hz; the receiver waits up to 1 s after the last.
ProbeResult probe(const NetnsPair& pair, int count = kProbes) {
  const int rx = udp_socket_in(pair.names().robot_ns);
  const int tx = udp_socket_in(pair.names().hmi_ns);
  const sockaddr_in to = address(kRobotAddress);
  if (bind(rx, reinterpret_cast<const sockaddr*>(&to), sizeof to) != 0)
    throw std::runtime_error("bind failed");
  timeval tv{1, 0};  // the guest is slow: >= 1 s receive timeouts
  setsockopt(rx, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  // The kernel's reception stamp (CLOCK_REALTIME) of each datagram: when the receiving
  // thread gets to run does not count (a loaded guest runs it late).
  const int on = 1;
  setsockopt(rx, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on);
  ProbeResult r;
  std::atomic<bool> sending{true};
  std::thread receiver([&] {
    for (;;) {
      std::int64_t sent_ns = 0;
      iovec iov{&sent_ns, sizeof sent_ns};
      alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec))];
      msghdr msg{};
      msg.msg_iov = &iov;
      msg.msg_iovlen = 1;
      msg.msg_control = control;
      msg.msg_controllen = sizeof control;
      const ssize_t n = recvmsg(rx, &msg, 0);
      if (n == static_cast<ssize_t>(sizeof sent_ns)) {
        std::int64_t rx_ns = realtime_ns();
        for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
          if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
            timespec ts{};
            std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
            rx_ns = static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
          }
        }
        r.one_way_ms.push_back(static_cast<double>(rx_ns - sent_ns) * 1e-6);
      } else if (!sending) {
        break;  // timed out after the last datagram
      }
    }
  });
  auto next = std::chrono::steady_clock::now();
  for (int i = 0; i < count; ++i) {
    const std::int64_t now = realtime_ns();
    if (sendto(tx, &now, sizeof now, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to) ==
        sizeof now)
      ++r.sent;
    next += kProbePeriod;
    std::this_thread::sleep_until(next);
  }
  sending = false;
  receiver.join();
  close(rx);
  close(tx);
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

const Scenario& scenario(const std::string& name) {
  for (const auto& s : scenario_table()) {
    if (s.name == name) return s;
  }
  throw std::runtime_error("no scenario " + name);
}

class FaultNetemPath : public ::testing::Test {
 protected:
  void SetUp() override {
    if (geteuid() != 0) {
      if (netem_required()) FAIL() << "netem check required but not root";
      GTEST_SKIP() << "needs root (network namespaces, tc)";
    }
    pair_ = std::make_unique<NetnsPair>();
    if (!netem_available(*pair_)) {
      if (netem_required())
        FAIL() << "SATYRR_REQUIRE_NETEM is set but `tc qdisc add ... netem` fails";
      GTEST_SKIP() << "this kernel has no sch_netem (run through tests/uml/run_netem_test.sh)";
    }
    // Neighbour (ARP) entries resolved before netem is on: a dropped ARP request would hold
    // the first probes in the neighbour queue, which is not the qdisc's loss.
    ASSERT_GT(probe(*pair_, 20).one_way_ms.size(), 0U);
  }
  // The suite's command for `s` on the HMI's egress, as run_scenario switches it on.
  void switch_on(const Scenario& s) {
    const auto& n = pair_->names();
    run_checked(in_netns(n.hmi_ns, netem_argv(s, n.hmi_if)));
  }
  QdiscCounts counts() const { return qdisc_counts(pair_->names().hmi_ns, pair_->names().hmi_if); }

  std::unique_ptr<NetnsPair> pair_;
};

TEST_F(FaultNetemPath, baseline_probe_stream_arrives_complete_and_fast) {
  const ProbeResult r = probe(*pair_);
  ASSERT_EQ(r.sent, kProbes);
  EXPECT_EQ(static_cast<int>(r.one_way_ms.size()), kProbes);
  EXPECT_LT(median(r.one_way_ms), 5.0) << "the reference the delay check is measured against";
}

TEST_F(FaultNetemPath, loss_scenario_drops_its_share_of_the_probe_stream_counted_by_the_qdisc) {
  const Scenario& s = scenario("loss_30pct_both");
  ASSERT_EQ(s.kind, FaultKind::kLoss);
  switch_on(s);
  const ProbeResult r = probe(*pair_);
  const QdiscCounts q = counts();
  ASSERT_EQ(r.sent, kProbes);
  const double lost_pct = 100.0 * (kProbes - static_cast<double>(r.one_way_ms.size())) / kProbes;
  // Binomial: sd = sqrt(p(1-p)/n) = 1.9 pp at p = 0.3, n = 600; 4 sd.
  const double tol = 4.0 * 100.0 * std::sqrt(0.3 * 0.7 / kProbes);
  EXPECT_NEAR(lost_pct, s.loss_percent, tol) << "asked " << s.loss_percent << " %";
  // Every probe went through the qdisc: its drops are the probes lost (plus at most a few
  // ARP frames it dropped too).
  const auto lost = static_cast<std::uint64_t>(kProbes - static_cast<int>(r.one_way_ms.size()));
  std::cout << "netem loss: asked " << s.loss_percent << " %, probes lost " << lost_pct << " % ("
            << lost << "/" << kProbes << "), qdisc sent " << q.sent << " dropped " << q.dropped
            << "\n";
  EXPECT_GE(q.sent + q.dropped, static_cast<std::uint64_t>(kProbes));
  EXPECT_GE(q.dropped, lost);
  EXPECT_LE(q.dropped, lost + 5);
}

TEST_F(FaultNetemPath, delay_scenario_adds_its_delay_to_the_probe_stream) {
  const ProbeResult base = probe(*pair_);
  const Scenario& s = scenario("delay_50ms_command");
  ASSERT_EQ(s.kind, FaultKind::kDelay);
  switch_on(s);
  const ProbeResult r = probe(*pair_);
  ASSERT_EQ(r.sent, kProbes);
  EXPECT_EQ(static_cast<int>(r.one_way_ms.size()), kProbes) << "delay alone loses nothing";
  const double added = median(r.one_way_ms) - median(base.one_way_ms);
  std::cout << "netem delay: asked " << s.delay.delay_ms << " +- " << s.delay.jitter_ms
            << " ms, median one-way " << median(r.one_way_ms) << " ms (baseline "
            << median(base.one_way_ms) << " ms), added " << added << " ms\n";
  // The suite's own tolerance for an injected delay.
  EXPECT_NEAR(added, s.delay.delay_ms, delay_tolerance_ms(s.delay.delay_ms))
      << "median one-way " << median(r.one_way_ms) << " ms, baseline " << median(base.one_way_ms)
      << " ms";
  const QdiscCounts q = counts();
  EXPECT_GE(q.sent, static_cast<std::uint64_t>(kProbes));
  EXPECT_EQ(q.dropped, 0U);
}

TEST(FaultNetemCommand, scenarios_map_to_the_netem_arguments_they_ask_for) {
  const auto loss = netem_argv(scenario("loss_30pct_both"), "sfh1");
  EXPECT_EQ(loss, (std::vector<std::string>{"tc", "qdisc", "add", "dev", "sfh1", "root", "netem",
                                            "loss", "30.000000%"}));
  const auto delay = netem_argv(scenario("delay_50ms_command"), "sfh1");
  EXPECT_EQ(delay, (std::vector<std::string>{"tc", "qdisc", "add", "dev", "sfh1", "root", "netem",
                                             "delay", "50.000000ms", "10.000000ms"}));
  const QdiscCounts c = parse_qdisc_counts(
      "qdisc netem 8001: root refcnt 2 limit 1000 loss 30%\n Sent 40572 bytes 423 pkt (dropped "
      "177, overlimits 0 requeues 0)\n");
  EXPECT_EQ(c.sent, 423U);
  EXPECT_EQ(c.dropped, 177U);
}

}  // namespace
