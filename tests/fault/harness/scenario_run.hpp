#pragma once
// Runs one scenario in a NetnsPair: rulesets and counters in both namespaces, both agents
// (`ip netns exec`), the fault switched on and off on the scenario's timeline, the operator's
// arm/re-arm through the HMI's operator FIFO when the HMI has one, then every counter and
// both summaries collected. Children and injections are removed on every path out.
#include <string>

#include "netns_pair.hpp"
#include "scenario.hpp"

namespace satyrr::fault {

struct RunEnv {
  std::string robot_agent, hmi_agent, delayer;
  std::string config_dir;     // robot.yaml, hmi.yaml of the suite
  std::string profiles_file;  // deploy/dds/satyrr_profiles.xml
  bool use_netem = false;     // netem present and not disabled
};

// "netem" when `tc qdisc add ... netem` works in the namespace (and SATYRR_FAULT_NO_NETEM is
// unset), "fallback" otherwise.
bool netem_available(const NetnsPair& pair);

ScenarioResult run_scenario(const Scenario& s, int domain_id, const RunEnv& env,
                            const NetnsPair& pair);

}  // namespace satyrr::fault
