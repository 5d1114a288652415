#include "satyrr/monitor/sse.hpp"

namespace satyrr::monitor {

std::string sse_event(const std::string& event, const std::string& data) {
  std::string out;
  out.reserve(event.size() + data.size() + 24);
  if (!event.empty()) {
    out += "event: ";
    for (const char c : event) out += (c == '\n' || c == '\r') ? ' ' : c;
    out += '\n';
  }
  out += "data: ";
  for (std::size_t i = 0; i < data.size(); ++i) {
    const char c = data[i];
    if (c == '\r' || c == '\n') {
      if (c == '\r' && i + 1 < data.size() && data[i + 1] == '\n') ++i;
      out += "\ndata: ";
    } else {
      out += c;
    }
  }
  out += "\n\n";
  return out;
}

std::string sse_comment(const std::string& text) {
  std::string out = ": ";
  for (const char c : text) out += (c == '\n' || c == '\r') ? ' ' : c;
  out += "\n\n";
  return out;
}

}  // namespace satyrr::monitor
