#include "satyrr/recorder/recorder_summary.hpp"

#include <sstream>

namespace satyrr::recorder {

std::string format_recorder_summary(const Recorder& rec, const std::string& root_key) {
  std::ostringstream o;
  o << root_key << ":\n  bag: \"" << rec.dir() << "\"\n  state: \""
    << recorder_state_name(rec.state()) << "\"\n";
  if (!rec.stop_message().empty()) o << "  message: \"" << rec.stop_message() << "\"\n";
  o << "  files: " << rec.file_count() << "\n  topics:\n";
  for (const auto& c : rec.counts()) {
    o << "    " << c.topic << ":\n      received: " << c.received
      << "\n      written: " << c.written << "\n      dropped_ring: " << c.dropped_ring
      << "\n      dropped_write: " << c.dropped_write << "\n";
  }
  return o.str();
}

}  // namespace satyrr::recorder
