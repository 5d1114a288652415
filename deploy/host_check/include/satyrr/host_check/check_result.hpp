#pragma once
// One line of the host check's report and the verdict over all of them.
#include <string>
#include <vector>

namespace satyrr::host_check {

enum class Level { kPass, kWarn, kFail, kSkip };

struct CheckResult {
  std::string name;  // e.g. "kernel preemption"
  Level level = Level::kSkip;
  std::string detail;  // what was found, and what to do when it is not PASS
};

const char* level_name(Level level);  // "PASS", "WARN", "FAIL", "SKIP"
// Ready for the loop: no FAIL line (WARN lines are accepted).
bool host_ready(const std::vector<CheckResult>& results);
// The readable report: one "LEVEL  name  detail" line per check and a RESULT line.
std::string format_report(const std::vector<CheckResult>& results);

}  // namespace satyrr::host_check
