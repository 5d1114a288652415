// fault_delayer: an NFQUEUE program that holds the packets an nftables rule queues to it and
// releases them later (delay with jitter, reordering by holding some back, duplication by
// re-sending a marked copy through a raw socket), counting what it did. The network-fault
// suite runs it inside a namespace on the sender's egress:
//   nft: oifname IF udp dport PORT meta mark != MARK counter queue num Q
//   fault_delayer --queue Q --delay-ms 20 --jitter-ms 4 --mark MARK --stats-file F --ready-file R
// SIGTERM/SIGINT: release what is still held, write the stats (YAML) and exit 0.
#include <arpa/inet.h>
#include <libnetfilter_queue/libnetfilter_queue.h>
#include <linux/netfilter.h>
#include <netinet/ip.h>
#include <poll.h>
#include <sched.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "delay_schedule.hpp"
#include "satyrr/common/unique_fd.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

std::int64_t now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

struct Held {
  std::uint32_t id = 0;
  std::uint64_t index = 0;  // arrival order
  std::int64_t arrival_ns = 0;
  bool held_back = false;
  std::vector<unsigned char> copy;  // payload to duplicate, empty otherwise
};

struct Stats {
  std::uint64_t queued = 0, released = 0, held_back = 0, overtaken = 0, duplicated = 0;
  std::uint64_t duplicate_send_errors = 0, verdict_errors = 0, enobufs = 0;
  std::vector<double> hold_ms;
};

struct State {
  satyrr::fault::DelaySchedule* schedule = nullptr;
  std::multimap<std::int64_t, Held> pending;  // by release time
  std::uint64_t next_index = 0;
  std::uint64_t highest_released_index = 0;
  bool any_released = false;
  Stats stats;
  nfq_q_handle* qh = nullptr;
  satyrr::UniqueFd raw_fd;
};

int on_packet(nfq_q_handle*, nfgenmsg*, nfq_data* nfa, void* data) {
  auto& st = *static_cast<State*>(data);
  const nfqnl_msg_packet_hdr* ph = nfq_get_msg_packet_hdr(nfa);
  if (ph == nullptr) return 0;
  Held h;
  h.id = ntohl(ph->packet_id);
  h.index = st.next_index++;
  h.arrival_ns = now_ns();
  const satyrr::fault::DelayDecision d = st.schedule->on_packet(h.arrival_ns);
  h.held_back = d.held_back;
  if (d.duplicate) {
    unsigned char* payload = nullptr;
    const int len = nfq_get_payload(nfa, &payload);
    if (len > 0) h.copy.assign(payload, payload + len);
  }
  ++st.stats.queued;
  if (d.held_back) ++st.stats.held_back;
  st.pending.emplace(d.release_ns, std::move(h));
  return 0;
}

void send_copy(State& st, const std::vector<unsigned char>& pkt) {
  if (pkt.size() < sizeof(iphdr)) return;
  iphdr ip{};
  std::memcpy(&ip, pkt.data(), sizeof ip);
  sockaddr_in dst{};
  dst.sin_family = AF_INET;
  dst.sin_addr.s_addr = ip.daddr;
  const ssize_t n = sendto(st.raw_fd.get(), pkt.data(), pkt.size(), 0,
                           reinterpret_cast<sockaddr*>(&dst), sizeof dst);
  if (n == static_cast<ssize_t>(pkt.size())) {
    ++st.stats.duplicated;
  } else {
    ++st.stats.duplicate_send_errors;
  }
}

void release_due(State& st, std::int64_t now, bool all) {
  while (!st.pending.empty() && (all || st.pending.begin()->first <= now)) {
    Held h = std::move(st.pending.begin()->second);
    st.pending.erase(st.pending.begin());
    if (nfq_set_verdict(st.qh, h.id, NF_ACCEPT, 0, nullptr) < 0) ++st.stats.verdict_errors;
    ++st.stats.released;
    if (st.any_released && h.index < st.highest_released_index) ++st.stats.overtaken;
    if (!st.any_released || h.index > st.highest_released_index)
      st.highest_released_index = h.index;
    st.any_released = true;
    st.stats.hold_ms.push_back(static_cast<double>(now_ns() - h.arrival_ns) * 1e-6);
    if (!h.copy.empty()) send_copy(st, h.copy);
  }
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

void write_stats(const std::string& path, const Stats& s, const satyrr::fault::DelayParams& p) {
  std::ofstream f(path);
  double mean = 0.0;
  for (double x : s.hold_ms) mean += x;
  if (!s.hold_ms.empty()) mean /= static_cast<double>(s.hold_ms.size());
  f << "fault_delayer:\n"
    << "  asked: {delay_ms: " << p.delay_ms << ", jitter_ms: " << p.jitter_ms
    << ", reorder_percent: " << p.reorder_percent << ", reorder_extra_ms: " << p.reorder_extra_ms
    << ", duplicate_percent: " << p.duplicate_percent << "}\n"
    << "  queued: " << s.queued << "\n  released: " << s.released
    << "\n  held_back: " << s.held_back << "\n  overtaken: " << s.overtaken
    << "\n  duplicated: " << s.duplicated
    << "\n  duplicate_send_errors: " << s.duplicate_send_errors
    << "\n  verdict_errors: " << s.verdict_errors << "\n  enobufs: " << s.enobufs
    << "\n  hold_ms: {mean: " << mean << ", p50: " << quantile(s.hold_ms, 0.5)
    << ", p99: " << quantile(s.hold_ms, 0.99) << ", max: " << quantile(s.hold_ms, 1.0) << "}\n";
}

int usage() {
  std::fprintf(
      stderr,
      "usage: fault_delayer --queue N [--delay-ms D] [--jitter-ms J] [--reorder-percent P "
      "--reorder-extra-ms E] [--duplicate-percent P --mark M] [--seed S] [--fifo-priority P] "
      "--stats-file F [--ready-file F]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  satyrr::fault::DelayParams p;
  int queue = -1, fifo_priority = 0;
  unsigned mark = 0;
  unsigned long long seed = 1;
  std::string stats_file, ready_file;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    const char* v = argv[i + 1];
    if (k == "--queue")
      queue = std::atoi(v);
    else if (k == "--delay-ms")
      p.delay_ms = std::atof(v);
    else if (k == "--jitter-ms")
      p.jitter_ms = std::atof(v);
    else if (k == "--reorder-percent")
      p.reorder_percent = std::atof(v);
    else if (k == "--reorder-extra-ms")
      p.reorder_extra_ms = std::atof(v);
    else if (k == "--duplicate-percent")
      p.duplicate_percent = std::atof(v);
    else if (k == "--mark")
      mark = static_cast<unsigned>(std::strtoul(v, nullptr, 0));
    else if (k == "--seed")
      seed = std::strtoull(v, nullptr, 0);
    else if (k == "--fifo-priority")
      fifo_priority = std::atoi(v);
    else if (k == "--stats-file")
      stats_file = v;
    else if (k == "--ready-file")
      ready_file = v;
    else
      return usage();
  }
  if (queue < 0 || stats_file.empty() || (argc % 2) != 1) return usage();
  try {
    satyrr::fault::validate(p);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fault_delayer: %s\n", e.what());
    return 2;
  }
  if (p.duplicate_percent > 0.0 && mark == 0) {
    std::fprintf(
        stderr,
        "fault_delayer: duplication needs --mark (the queue rule must skip marked copies)\n");
    return 2;
  }
  satyrr::fault::DelaySchedule schedule(p, seed);
  State st;
  st.schedule = &schedule;

  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  if (fifo_priority > 0) {
    sched_param sp{};
    sp.sched_priority = fifo_priority;
    if (sched_setscheduler(0, SCHED_FIFO, &sp) != 0)
      std::fprintf(stderr, "fault_delayer: warning: no SCHED_FIFO\n");
  }
  nfq_handle* h = nfq_open();
  if (h == nullptr) {
    std::perror("fault_delayer: nfq_open");
    return 1;
  }
  st.qh = nfq_create_queue(h, static_cast<std::uint16_t>(queue), &on_packet, &st);
  if (st.qh == nullptr) {
    std::perror("fault_delayer: nfq_create_queue");
    return 1;
  }
  if (nfq_set_mode(st.qh, p.duplicate_percent > 0.0 ? NFQNL_COPY_PACKET : NFQNL_COPY_META, 0xffff) <
      0) {
    std::perror("fault_delayer: nfq_set_mode");
    return 1;
  }
  nfq_set_queue_maxlen(st.qh, 16384);
  nfnl_rcvbufsiz(nfq_nfnlh(h), 8u << 20);
  if (p.duplicate_percent > 0.0) {
    st.raw_fd.reset(socket(AF_INET, SOCK_RAW, IPPROTO_RAW));
    if (!st.raw_fd.valid() ||
        setsockopt(st.raw_fd.get(), SOL_SOCKET, SO_MARK, &mark, sizeof mark) != 0) {
      std::perror("fault_delayer: raw socket with SO_MARK");
      return 1;
    }
  }
  if (!ready_file.empty()) std::ofstream(ready_file) << "ready\n";

  const int fd = nfq_fd(h);
  std::vector<char> buf(1 << 17);
  while (g_stop == 0) {
    const std::int64_t now = now_ns();
    release_due(st, now, false);
    timespec timeout{0, 50'000'000};
    if (!st.pending.empty()) {
      const std::int64_t wait = std::max<std::int64_t>(0, st.pending.begin()->first - now);
      timeout = {static_cast<time_t>(wait / 1000000000LL), static_cast<long>(wait % 1000000000LL)};
    }
    pollfd pfd{fd, POLLIN, 0};
    const int r = ppoll(&pfd, 1, &timeout, nullptr);
    if (r > 0 && (pfd.revents & POLLIN) != 0) {
      for (;;) {
        const ssize_t n = recv(fd, buf.data(), buf.size(), MSG_DONTWAIT);
        if (n > 0) {
          nfq_handle_packet(h, buf.data(), static_cast<int>(n));
          continue;
        }
        if (n < 0 && errno == ENOBUFS) {
          ++st.stats.enobufs;
          continue;
        }
        break;
      }
    }
  }
  release_due(st, now_ns(), true);
  write_stats(stats_file, st.stats, p);
  nfq_destroy_queue(st.qh);
  nfq_close(h);
  return 0;
}
