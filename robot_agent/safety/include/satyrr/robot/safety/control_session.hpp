#pragma once
// Who controls (SAFETY.md "Exclusive control", "Control authority"): the session that armed,
// bound to the writer of its arming command, released when it announces its end or after
// session_timeout_s without a command of it. Judges the step's command against it (the
// CommandVerdict) and counts the rejected and invalid commands, each distinct one once. Pure.
#include <cstdint>

#include "satyrr/common/writer_id.hpp"
#include "satyrr/robot/safety/control_binding.hpp"
#include "satyrr/robot/safety/safety_config.hpp"
#include "satyrr/robot/safety/safety_io.hpp"

namespace satyrr::robot::safety {

// The step's command as the supervisor sees it.
struct CommandVerdict {
  bool present = false;
  bool fresh = false;           // age within command_stale_s
  bool own = false;             // nobody holds control, or this session does (from its writer)
  bool foreign = false;         // not own
  bool foreign_writer = false;  // the controlling session's id from another writer
  SafetyReason value_status = SafetyReason::kNone;
  std::int64_t rx_ns = 0;          // its reception (now - age)
  bool session_ended = false;      // the controlling session announced its end this step
  bool session_timed_out = false;  // ... or was released by session_timeout_s this step
};

// Counts distinct (session, seq) keys: the same command seen in many steps counts once.
class DistinctCount {
 public:
  void count(std::uint64_t session, std::uint32_t seq) noexcept {
    if (counted_ && session == session_ && seq == seq_) return;
    ++n_;
    counted_ = true;
    session_ = session;
    seq_ = seq;
  }
  std::uint64_t value() const noexcept { return n_; }

 private:
  bool counted_ = false;
  std::uint64_t session_ = 0;
  std::uint32_t seq_ = 0;
  std::uint64_t n_ = 0;
};

class ControlSession {
 public:
  CommandVerdict update(const SafetyInput& in, const SafetyConfig& cfg) noexcept;
  // Arming gives control to the arming command's session, bound to its writer.
  void bind(const CommandInput& c, std::int64_t rx_ns) noexcept;
  // The controlling session's newest command is older than command_stale_s (its last one
  // counts after a release too).
  bool stale(std::int64_t now_ns, const SafetyConfig& cfg) const noexcept;

  std::uint64_t session() const noexcept { return session_; }
  ControlBinding binding() const noexcept {
    return {session_, session_ != 0 ? writer_ : WriterId{}};
  }
  std::uint64_t rejected_foreign() const noexcept { return foreign_.value(); }
  std::uint64_t rejected_foreign_writer() const noexcept { return foreign_writer_.value(); }
  std::uint64_t invalid() const noexcept { return invalid_.value(); }

 private:
  std::uint64_t session_ = 0;  // 0: nobody holds control
  WriterId writer_;            // the arming command's writer (control_binding.hpp)
  std::int64_t last_rx_ns_ = 0;
  DistinctCount foreign_;
  DistinctCount foreign_writer_;  // by seq only
  DistinctCount invalid_;
};

}  // namespace satyrr::robot::safety
