#pragma once
// A MonitorSnapshot as one line of JSON (no newline inside, so it fits one SSE data field).
// Non-finite numbers are written as null (JSON has no NaN/inf).
#include <string>

#include "satyrr/monitor/monitor_snapshot.hpp"

namespace satyrr::monitor {

std::string to_json(const MonitorSnapshot& s);

// `text` as a JSON string literal, quotes included (", \, control characters escaped).
std::string json_string(const std::string& text);

}  // namespace satyrr::monitor
