#include "satyrr/host_check/check_result.hpp"

#include <algorithm>
#include <cstdio>

namespace satyrr::host_check {

const char* level_name(Level level) {
  switch (level) {
    case Level::kPass:
      return "PASS";
    case Level::kWarn:
      return "WARN";
    case Level::kFail:
      return "FAIL";
    case Level::kSkip:
      return "SKIP";
  }
  return "?";
}

bool host_ready(const std::vector<CheckResult>& results) {
  return std::none_of(results.begin(), results.end(),
                      [](const CheckResult& r) { return r.level == Level::kFail; });
}

std::string format_report(const std::vector<CheckResult>& results) {
  std::string out;
  int warn = 0;
  int fail = 0;
  for (const auto& r : results) {
    char head[64];
    std::snprintf(head, sizeof(head), "%-5s %-18s ", level_name(r.level), r.name.c_str());
    out += head;
    out += r.detail;
    out += '\n';
    warn += r.level == Level::kWarn ? 1 : 0;
    fail += r.level == Level::kFail ? 1 : 0;
  }
  char tail[96];
  std::snprintf(tail, sizeof(tail), "RESULT: %s (%d FAIL, %d WARN)\n",
                fail == 0 ? "READY" : "NOT READY", fail, warn);
  return out + tail;
}

}  // namespace satyrr::host_check
