#pragma once
// Server-sent events framing (WHATWG HTML, "server-sent events"): one event per call.
#include <string>

namespace satyrr::monitor {

// "event: <event>\n" (when not empty), one "data: " line per line of `data` ("\r\n", "\r"
// and "\n" all end a line), then the blank line that dispatches the event. A newline in
// `event` would end the field early: it is replaced by a space.
std::string sse_event(const std::string& event, const std::string& data);

// A comment line (": text\n\n"), ignored by the browser: keeps idle proxies from closing.
std::string sse_comment(const std::string& text);

}  // namespace satyrr::monitor
