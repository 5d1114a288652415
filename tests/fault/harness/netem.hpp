#pragma once
// The netem path of the fault suite (kernels with sch_netem): the `tc qdisc add ... netem`
// command a scenario switches on at the sender's egress, and the qdisc's own counters read
// before it is removed. Used by run_scenario and tested on its own by
// fault_netem_path_test (inside the user-mode-linux guest when this kernel has no netem).
#include <cstdint>
#include <string>
#include <vector>

#include "scenario.hpp"

namespace satyrr::fault {

// `tc qdisc add dev VETH root netem ...` for a loss, delay, reorder or duplicate scenario.
std::vector<std::string> netem_argv(const Scenario& s, const std::string& veth);

struct QdiscCounts {
  std::uint64_t sent = 0, dropped = 0;  // packets (tc -s: "Sent B bytes P pkt (dropped D, ...")
};
// Parses `tc -s qdisc show dev X` output (the root qdisc's line); zeros when absent.
QdiscCounts parse_qdisc_counts(const std::string& tc_output);
QdiscCounts qdisc_counts(const std::string& ns, const std::string& dev);

}  // namespace satyrr::fault
