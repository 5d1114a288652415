#include "nft_rules.hpp"

#include <cmath>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace satyrr::fault {

DdsPorts dds_ports(int domain_id) {
  const int base = 7400 + 250 * domain_id;
  return {base + 10, base + 11, base + 12, base + 13};
}

std::string base_ruleset(const std::string& veth, int own_user_port, int peer_user_port) {
  std::ostringstream o;
  o << "table inet " << kNftTable << " {\n";
  for (const char* c :
       {"tx_user", "tx_meta", "tx_dup", "rx_user", "rx_user_drop", "rx_meta", "rx_meta_drop"}) {
    o << "  counter " << c << " {}\n";
  }
  o << "  chain egress_user {\n    meta mark " << kDuplicateMark
    << " counter name \"tx_dup\" accept\n  }\n"
    << "  chain ingress_user {\n  }\n"
    << "  chain ingress_meta {\n  }\n"
    << "  chain egress {\n    type filter hook output priority -10; policy accept;\n"
    << "    oifname \"" << veth << "\" udp dport " << peer_user_port
    << " counter name \"tx_user\" jump egress_user\n"
    << "    oifname \"" << veth << "\" udp dport != " << peer_user_port
    << " counter name \"tx_meta\"\n  }\n"
    << "  chain ingress {\n    type filter hook input priority -10; policy accept;\n"
    << "    iifname \"" << veth << "\" udp dport " << own_user_port
    << " counter name \"rx_user\" jump ingress_user\n"
    << "    iifname \"" << veth << "\" udp dport != " << own_user_port
    << " counter name \"rx_meta\" jump ingress_meta\n  }\n"
    << "}\n";
  return o.str();
}

std::string loss_rule(double percent) {
  if (!(percent > 0.0 && percent <= 100.0))
    throw std::invalid_argument("loss percent must be in (0, 100]");
  const long per_mille = std::lround(percent * 10.0);
  return "numgen random mod 1000 < " + std::to_string(per_mille) +
         " counter name \"rx_user_drop\" drop\n";
}

std::string user_blackout_rule() { return "counter name \"rx_user_drop\" drop\n"; }
std::string meta_blackout_rule() { return "counter name \"rx_meta_drop\" drop\n"; }

std::vector<std::string> queue_rule_argv(const std::string& veth, int peer_user_port,
                                         int queue_num) {
  return {"iptables",
          "-w",
          "-A",
          "OUTPUT",
          "-o",
          veth,
          "-p",
          "udp",
          "--dport",
          std::to_string(peer_user_port),
          "-m",
          "mark",
          "!",
          "--mark",
          std::to_string(kDuplicateMark),
          "-j",
          "NFQUEUE",
          "--queue-num",
          std::to_string(queue_num)};
}

std::string add_rules(const std::string& chain, const std::string& rules) {
  std::ostringstream o;
  std::istringstream in(rules);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) o << "add rule inet " << kNftTable << " " << chain << " " << line << "\n";
  }
  return o.str();
}

std::string flush_chain(const std::string& chain) {
  return std::string("flush chain inet ") + kNftTable + " " + chain + "\n";
}

std::map<std::string, CounterValue> parse_counters(const std::string& text) {
  std::map<std::string, CounterValue> out;
  static const std::regex re(R"(counter\s+(\w+)\s*\{\s*packets\s+(\d+)\s+bytes\s+(\d+))");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
       ++it) {
    out[(*it)[1].str()] = {std::stoull((*it)[2].str()), std::stoull((*it)[3].str())};
  }
  return out;
}

}  // namespace satyrr::fault
