#pragma once
// nftables rulesets of the fault suite (pure text in, text out). One table per namespace,
// `inet satyrr_fault`, with named counters that separate the agents' own user traffic
// (the DDS user-data unicast port of the peer / of this host, for the scenario's domain)
// from everything else (discovery, ARP-free UDP):
//
//   output, oif veth:  udp dport PEER_USER  -> tx_user, then chain egress_user
//                        egress_user: meta mark DUP -> tx_dup accept  (the delayer's copies)
//                                     (the NFQUEUE rule lives in iptables-nft: see queue_rule_argv)
//                      other udp            -> tx_meta  (priority -10: before iptables-nft)
//   input, iif veth:   udp dport OWN_USER   -> rx_user, then chain ingress_user
//                                     [fault: numgen random mod 1000 < N counter rx_user_drop drop]
//                      other udp            -> rx_meta, then chain ingress_meta
//                                     [blackout: counter rx_meta_drop drop]
//
// The fault rules go into the per-fault chains, which the harness fills and flushes while
// the agents run; the counters keep counting across a flush.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace satyrr::fault {

inline constexpr const char* kNftTable = "satyrr_fault";
inline constexpr std::uint32_t kDuplicateMark = 0x5a17;

// RTPS well-known ports (PB 7400, DG 250, d0 0 / d1 10 / d3 11, PG 2): the agents use fixed
// participant ids, robot 0 and HMI 1.
struct DdsPorts {
  int robot_meta = 0, robot_user = 0, hmi_meta = 0, hmi_user = 0;
};
DdsPorts dds_ports(int domain_id);

std::string base_ruleset(const std::string& veth, int own_user_port, int peer_user_port);
// Rules for the per-fault chains (one per line, for `nft -f`).
std::string loss_rule(double percent);  // into ingress_user
std::string user_blackout_rule();       // into ingress_user
std::string meta_blackout_rule();       // into ingress_meta
// This kernel has no nft `queue` expression (CONFIG_NFT_QUEUE unset) but has the xtables
// NFQUEUE target through nft_compat: the queue rule is an iptables-nft rule (OUTPUT, filter
// priority 0, after our counters at -10) that skips the delayer's own marked copies.
std::vector<std::string> queue_rule_argv(const std::string& veth, int peer_user_port,
                                         int queue_num);
std::string add_rules(const std::string& chain, const std::string& rules);
std::string flush_chain(const std::string& chain);

struct CounterValue {
  std::uint64_t packets = 0;
  std::uint64_t bytes = 0;
};
// Parses `nft list counters table inet satyrr_fault`.
std::map<std::string, CounterValue> parse_counters(const std::string& text);

}  // namespace satyrr::fault
