#include "scenario_run.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <thread>

#include "command.hpp"
#include "netem.hpp"
#include "nft_rules.hpp"
#include "satyrr/common/unique_fd.hpp"
#include "satyrr/testing/process.hpp"

namespace satyrr::fault {
namespace {

using Clock = std::chrono::steady_clock;
using satyrr::testing::ChildProcess;

struct Host {
  std::string ns, veth;
  int own_user = 0, peer_user = 0;
};

// A child registered for signal cleanup for as long as it lives.
class Child {
 public:
  Child(const std::string& ns, const std::vector<std::string>& argv, const std::string& log) {
    std::vector<std::string> args = {"--net=/run/netns/" + ns, "--"};
    args.insert(args.end(), argv.begin(), argv.end());
    proc_ = std::make_unique<ChildProcess>(nsenter_program(), args, log);
    NetnsPair::register_child(proc_->pid());
  }
  ~Child() { NetnsPair::unregister_child(proc_->pid()); }
  ChildProcess& operator*() { return *proc_; }
  ChildProcess* operator->() { return proc_.get(); }

 private:
  std::unique_ptr<ChildProcess> proc_;
};

std::string nft(const std::string& ns, const std::string& script) {
  return run_checked(in_netns(ns, {"nft", "-f", "-"}), script);
}

std::map<std::string, CounterValue> counters(const std::string& ns) {
  return parse_counters(
      run_checked(in_netns(ns, {"nft", "list", "counters", "table", "inet", kNftTable})));
}

std::string config_text(const std::string& base_file, const std::string& profiles) {
  std::string t = satyrr::testing::read_file(base_file);
  // Paths relative to tests/fault/config/ that reach the source root become absolute.
  const std::string root = profiles.substr(0, profiles.rfind("/deploy/dds/"));
  const std::string rel = "../../../";
  for (auto at = t.find(rel); at != std::string::npos; at = t.find(rel, at))
    t.replace(at, rel.size(), root + "/");
  return t;
}

DelayerCounts read_delayer(const std::string& file) {
  DelayerCounts d;
  YAML::Node n;
  try {
    n = YAML::LoadFile(file)["fault_delayer"];
  } catch (const std::exception&) {
    return d;
  }
  if (!n) return d;
  d.ran = true;
  d.queued = n["queued"].as<std::uint64_t>();
  d.released = n["released"].as<std::uint64_t>();
  d.held_back = n["held_back"].as<std::uint64_t>();
  d.overtaken = n["overtaken"].as<std::uint64_t>();
  d.duplicated = n["duplicated"].as<std::uint64_t>();
  d.errors = n["verdict_errors"].as<std::uint64_t>() +
             n["duplicate_send_errors"].as<std::uint64_t>() + n["enobufs"].as<std::uint64_t>();
  d.hold_p50_ms = n["hold_ms"]["p50"].as<double>();
  d.hold_p99_ms = n["hold_ms"]["p99"].as<double>();
  d.hold_mean_ms = n["hold_ms"]["mean"].as<double>();
  return d;
}

void read_monitor(const YAML::Node& link, DirectionResult& d) {
  if (!link) return;
  d.received = link["received"].as<double>(0.0);
  d.lost = link["lost"].as<double>(0.0);
  d.loss_percent = link["loss_percent_total"].as<double>(0.0);
  d.reordered = link["reordered"].as<double>(0.0);
  d.duplicates = link["duplicates"].as<double>(0.0);
  d.one_way_valid = link["one_way_total"]["valid"].as<bool>(false);
  d.one_way_p50_ms = link["one_way_total"]["p50_ms"].as<double>(0.0);
  d.one_way_p99_ms = link["one_way_total"]["p99_ms"].as<double>(0.0);
}

bool uses_delayer(FaultKind k) {
  return k == FaultKind::kDelay || k == FaultKind::kReorder || k == FaultKind::kDuplicate;
}

}  // namespace

bool netem_available(const NetnsPair& pair) {
  if (std::getenv("SATYRR_FAULT_NO_NETEM") != nullptr) return false;
  const auto& n = pair.names();
  const bool ok = run_command(in_netns(n.hmi_ns, {"tc", "qdisc", "add", "dev", n.hmi_if, "root",
                                                  "netem", "delay", "1ms"}))
                      .status == 0;
  if (ok) run_command(in_netns(n.hmi_ns, {"tc", "qdisc", "del", "dev", n.hmi_if, "root"}));
  return ok;
}

ScenarioResult run_scenario(const Scenario& s, int domain_id, const RunEnv& env,
                            const NetnsPair& pair) {
  ScenarioResult r;
  const auto& n = pair.names();
  const DdsPorts ports = dds_ports(domain_id);
  const Host hmi{n.hmi_ns, n.hmi_if, ports.hmi_user, ports.robot_user};
  const Host robot{n.robot_ns, n.robot_if, ports.robot_user, ports.hmi_user};
  const std::string dir = satyrr::testing::make_temp_dir("fault-" + s.name);
  // Direction -> (sender, receiver).
  auto sender = [&](Direction d) -> const Host& { return d == Direction::kCommand ? hmi : robot; };
  auto receiver = [&](Direction d) -> const Host& {
    return d == Direction::kCommand ? robot : hmi;
  };
  std::vector<Direction> dirs;
  for (Direction d : {Direction::kCommand, Direction::kState}) {
    if (s.kind != FaultKind::kNone && s.affects(d)) dirs.push_back(d);
  }
  const bool netem = env.use_netem && s.kind != FaultKind::kBlackout &&
                     s.kind != FaultKind::kBandwidth && s.kind != FaultKind::kNone;
  switch (s.kind) {
    case FaultKind::kNone:
      r.mechanism = "none";
      break;
    case FaultKind::kLoss:
      r.mechanism = netem ? "netem loss" : "nft numgen drop (rx)";
      break;
    case FaultKind::kBlackout:
      r.mechanism = "nft drop-all (rx)";
      break;
    case FaultKind::kBandwidth:
      r.mechanism = "tbf (tx)";
      break;
    default:
      r.mechanism = netem ? "netem (tx)" : "NFQUEUE fault_delayer (tx)";
      break;
  }

  // Clean slate in both namespaces, then the counting rulesets.
  for (const Host* h : {&hmi, &robot}) {
    run_command(in_netns(h->ns, {"nft", "delete", "table", "inet", kNftTable}));
    run_command(in_netns(h->ns, {"iptables", "-w", "-F", "OUTPUT"}));
    run_command(in_netns(h->ns, {"tc", "qdisc", "del", "dev", h->veth, "root"}));
    nft(h->ns, base_ruleset(h->veth, h->own_user, h->peer_user));
  }

  // Delayers (one per delayed direction) run for the whole scenario; the queue rule is what
  // switches the fault on and off.
  std::vector<std::unique_ptr<Child>> delayers;
  std::vector<std::string> delayer_stats(2);
  if (uses_delayer(s.kind) && !netem) {
    for (Direction d : dirs) {
      const int idx = d == Direction::kCommand ? 0 : 1;
      delayer_stats[idx] = dir + "/delayer" + std::to_string(idx) + ".yaml";
      const std::string ready = dir + "/delayer" + std::to_string(idx) + ".ready";
      delayers.push_back(std::make_unique<Child>(
          sender(d).ns,
          std::vector<std::string>{env.delayer,
                                   "--queue",
                                   "3",
                                   "--delay-ms",
                                   std::to_string(s.delay.delay_ms),
                                   "--jitter-ms",
                                   std::to_string(s.delay.jitter_ms),
                                   "--reorder-percent",
                                   std::to_string(s.delay.reorder_percent),
                                   "--reorder-extra-ms",
                                   std::to_string(s.delay.reorder_extra_ms),
                                   "--duplicate-percent",
                                   std::to_string(s.delay.duplicate_percent),
                                   "--mark",
                                   std::to_string(kDuplicateMark),
                                   "--seed",
                                   std::to_string(domain_id * 10 + idx),
                                   "--fifo-priority",
                                   "70",
                                   "--stats-file",
                                   delayer_stats[idx],
                                   "--ready-file",
                                   ready},
          dir + "/delayer" + std::to_string(idx)));
      const auto until = Clock::now() + std::chrono::seconds(5);
      while (access(ready.c_str(), F_OK) != 0) {
        if (Clock::now() > until || (*delayers.back())->wait(0.0)) {
          throw std::runtime_error("fault_delayer did not start: " +
                                   (*delayers.back())->stderr_text());
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    }
  }

  auto fault_on = [&] {
    for (Direction d : dirs) {
      const Host& tx = sender(d);
      const Host& rx = receiver(d);
      if (netem) {
        run_checked(in_netns(tx.ns, netem_argv(s, tx.veth)));
        continue;
      }
      switch (s.kind) {
        case FaultKind::kLoss:
          nft(rx.ns, add_rules("ingress_user", loss_rule(s.loss_percent)));
          break;
        case FaultKind::kBlackout:
          nft(rx.ns, add_rules("ingress_user", user_blackout_rule()) +
                         add_rules("ingress_meta", meta_blackout_rule()));
          break;
        case FaultKind::kBandwidth:
          run_checked(in_netns(
              tx.ns, {"tc", "qdisc", "add", "dev", tx.veth, "root", "tbf", "rate",
                      std::to_string(static_cast<int>(s.rate_kbit)) + "kbit", "burst", "1600",
                      "latency", std::to_string(static_cast<int>(s.tbf_latency_ms)) + "ms"}));
          break;
        default:
          run_checked(in_netns(tx.ns, queue_rule_argv(tx.veth, tx.peer_user, 3)));
          break;
      }
    }
  };
  auto fault_off = [&] {
    for (Direction d : dirs) {
      const Host& tx = sender(d);
      const Host& rx = receiver(d);
      if (netem || s.kind == FaultKind::kBandwidth) {
        const auto [sent, dropped] = qdisc_counts(tx.ns, tx.veth);
        DirectionResult& dr = d == Direction::kCommand ? r.command : r.state;
        (netem ? dr.netem_sent : dr.tbf_sent) += sent;
        (netem ? dr.netem_dropped : dr.tbf_dropped) += dropped;
        run_command(in_netns(tx.ns, {"tc", "qdisc", "del", "dev", tx.veth, "root"}));
      } else if (s.kind == FaultKind::kLoss || s.kind == FaultKind::kBlackout) {
        nft(rx.ns, flush_chain("ingress_user") + flush_chain("ingress_meta"));
      } else if (uses_delayer(s.kind)) {
        run_command(in_netns(tx.ns, {"iptables", "-w", "-F", "OUTPUT"}));
      }
    }
  };

  // The harness is the operator: it arms (and re-arms) through the HMI's operator FIFO.
  const std::string fifo = dir + "/operator.fifo";
  if (mkfifo(fifo.c_str(), 0600) != 0) throw std::runtime_error("mkfifo " + fifo + " failed");
  const UniqueFd fifo_fd(
      open(fifo.c_str(), O_RDWR | O_NONBLOCK));  // never blocks, keeps the pipe open
  if (!fifo_fd.valid()) throw std::runtime_error("cannot open " + fifo);
  const std::vector<std::string> hmi_fifo_args = {"--set", "operator.fifo=" + fifo, "--set",
                                                  "operator.auto_arm=false"};
  auto operator_says = [&](const char* line) {
    if (write(fifo_fd.get(), line, std::strlen(line)) < 0)
      r.notes.push_back("operator FIFO write failed");
  };
  satyrr::testing::write_file(dir + "/robot.yaml",
                              config_text(env.config_dir + "/robot.yaml", env.profiles_file));
  satyrr::testing::write_file(dir + "/hmi.yaml",
                              config_text(env.config_dir + "/hmi.yaml", env.profiles_file));

  if (s.kind != FaultKind::kNone && s.whole_run()) fault_on();
  const std::string domain = std::to_string(domain_id);
  const auto robot_start = Clock::now();
  r.robot_start_unix_s =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  auto robot_t = [&] { return std::chrono::duration<double>(Clock::now() - robot_start).count(); };
  std::vector<std::string> robot_args = {
      env.robot_agent, "-c", dir + "/robot.yaml", "--domain-id",
      domain,          "-q", "--summary-file",    dir + "/robot_summary.yaml",
      "--state-dir",   dir};
  robot_args.insert(robot_args.end(), s.robot_args.begin(), s.robot_args.end());
  Child robot_p(robot.ns, robot_args, dir + "/robot");
  std::vector<std::string> hmi_args = {
      env.hmi_agent, "-c", dir + "/hmi.yaml", "--domain-id",
      domain,        "-q", "--summary-file",  dir + "/hmi_summary.yaml"};
  hmi_args.insert(hmi_args.end(), hmi_fifo_args.begin(), hmi_fifo_args.end());
  hmi_args.insert(hmi_args.end(), s.hmi_args.begin(), s.hmi_args.end());
  Child hmi_p(hmi.ns, hmi_args, dir + "/hmi");
  if (s.kind != FaultKind::kNone && s.whole_run()) r.fault_on_t_s = r.fault_on_done_t_s = 0.0;

  // Both streams flow once the receivers' counters move.
  const auto flow_deadline = Clock::now() + std::chrono::seconds(20);
  for (;;) {
    const auto rc = counters(robot.ns), hc = counters(hmi.ns);
    if (rc.at("rx_user").packets > 50 && hc.at("rx_user").packets > 50) break;
    if (Clock::now() > flow_deadline || robot_p->wait(0.0) || hmi_p->wait(0.0)) {
      r.notes.push_back("the agents' streams never both flowed through the veth within 20 s");
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const auto flow = Clock::now();
  auto at = [&](double t_s) {
    std::this_thread::sleep_until(flow + std::chrono::duration<double>(t_s));
  };
  operator_says("arm\n");
  r.arm_t_s = robot_t();
  if (!s.whole_run() && s.kind != FaultKind::kNone) {
    at(s.start_s);
    r.fault_on_t_s = robot_t();
    fault_on();
    r.fault_on_done_t_s = robot_t();
    if (s.duration_s > 0.0) {
      at(s.start_s + s.duration_s);
      r.fault_off_t_s = robot_t();
      fault_off();
      r.fault_off_done_t_s = robot_t();
      if (s.expect == Expect::kSafeStopThenRearm) {
        at(s.start_s + s.duration_s + 2.0);  // the operator looks, then re-arms
        operator_says("arm\n");
        r.rearm_t_s = robot_t();
      }
    }
  }
  at(s.run_s);
  if (s.kind != FaultKind::kNone && s.duration_s < 0.0) {
    r.fault_off_t_s = robot_t();
    fault_off();
    r.fault_off_done_t_s = robot_t();
  }
  r.hmi_stop_t_s = robot_t();
  hmi_p->signal(SIGTERM);
  const auto hs = hmi_p->wait(10.0);
  robot_p->signal(SIGTERM);
  const auto rs = robot_p->wait(10.0);
  r.hmi_status = hs.value_or(-1);
  r.robot_status = rs.value_or(-1);
  r.hmi_stderr = hmi_p->stderr_text();
  r.robot_stderr = robot_p->stderr_text();
  for (auto& d : delayers) {
    (*d)->signal(SIGTERM);
    if (!(*d)->wait(5.0)) r.notes.push_back("fault_delayer did not stop on SIGTERM");
  }
  r.command.delayer = delayer_stats[0].empty() ? DelayerCounts{} : read_delayer(delayer_stats[0]);
  r.state.delayer = delayer_stats[1].empty() ? DelayerCounts{} : read_delayer(delayer_stats[1]);

  const auto hc = counters(hmi.ns), rc = counters(robot.ns);
  auto fill_wire = [](DirectionResult& d, const std::map<std::string, CounterValue>& tx,
                      const std::map<std::string, CounterValue>& rx) {
    d.sent = tx.at("tx_user").packets;
    d.copies = tx.at("tx_dup").packets;
    d.meta_sent = tx.at("tx_meta").packets;
    d.arrived = rx.at("rx_user").packets;
    d.dropped = rx.at("rx_user_drop").packets;
    d.meta_arrived = rx.at("rx_meta").packets;
    d.meta_dropped = rx.at("rx_meta_drop").packets;
    if (d.dropped > 0 && d.arrived > 0) {
      d.wire_loss_percent = 100.0 * static_cast<double>(d.dropped) / static_cast<double>(d.arrived);
    } else if (d.tbf_dropped > 0 && d.sent > 0) {
      // tbf's own counters include discovery; the user port's egress/ingress counters do not.
      d.wire_loss_percent =
          std::max(0.0, 100.0 * (static_cast<double>(d.sent) - static_cast<double>(d.arrived)) /
                            static_cast<double>(d.sent));
    } else if (d.netem_sent > 0 && d.sent > 0) {
      const double lost = static_cast<double>(d.sent) + static_cast<double>(d.copies) -
                          static_cast<double>(d.arrived);
      d.wire_loss_percent = std::max(0.0, 100.0 * lost / static_cast<double>(d.sent));
    }
  };
  fill_wire(r.command, hc, rc);
  fill_wire(r.state, rc, hc);
  try {
    r.robot_summary = YAML::LoadFile(dir + "/robot_summary.yaml")["robot_agent"];
    r.hmi_summary = YAML::LoadFile(dir + "/hmi_summary.yaml")["hmi_agent"];
  } catch (const std::exception& e) {
    r.notes.push_back(std::string("summary missing: ") + e.what());
  }
  if (r.robot_summary) read_monitor(r.robot_summary["link"], r.command);
  if (r.hmi_summary) {
    read_monitor(r.hmi_summary["link"], r.state);
    r.rtt_valid = r.hmi_summary["link"]["rtt_total"]["valid"].as<bool>(false);
    r.rtt_p50_ms = r.hmi_summary["link"]["rtt_total"]["p50_ms"].as<double>(0.0);
  }
  // Leave the namespaces clean for the next scenario.
  for (const Host* h : {&hmi, &robot}) {
    run_command(in_netns(h->ns, {"iptables", "-w", "-F", "OUTPUT"}));
    run_command(in_netns(h->ns, {"tc", "qdisc", "del", "dev", h->veth, "root"}));
    run_command(in_netns(h->ns, {"nft", "delete", "table", "inet", kNftTable}));
  }
  return r;
}

}  // namespace satyrr::fault
