#pragma once
// The printed report of a fault-suite run: one block per scenario (injected, mechanism, on
// the wire by the injection's counters, by each agent's monitor, supervisor, outcome).
#include <string>
#include <vector>

#include "scenario.hpp"
#include "scenario_checks.hpp"

namespace satyrr::fault {

struct ReportRow {
  Scenario scenario;
  ScenarioResult result;
  std::vector<Check> checks;
};

std::string format_report(const std::vector<ReportRow>& rows, const std::string& mechanism_line);

}  // namespace satyrr::fault
