// FROZEN REFERENCE (tests only), see reference_supervisor.hpp.
// SafetySupervisor: the e-stop latch and who controls (session, writer, foreign and invalid command
// counts).
#include <cmath>

#include "reference_supervisor_detail.hpp"

namespace satyrr::robot::safety_reference {
using namespace supervisor_detail;

void SafetySupervisor::update_latch(const SafetyInput& in) noexcept {
  const EstopInput& e = in.estop;
  const EstopLatch before = latch_;
  if (e.hmi_estop) latch_.hmi = true;
  if (e.local_estop) latch_.local = true;
  // Each authority resets only its own latch, on the rising edge of its reset input, and
  // only once its cause is gone.
  const bool hmi_edge = e.hmi_reset && !prev_hmi_reset_;
  const bool local_edge = e.local_reset && !prev_local_reset_;
  prev_hmi_reset_ = e.hmi_reset;
  prev_local_reset_ = e.local_reset;
  if (hmi_edge && latch_.hmi) {
    if (e.hmi_estop)
      ++counters_.refused_estop_resets;
    else
      latch_.hmi = false;
  }
  if (local_edge && latch_.local) {
    if (e.local_estop)
      ++counters_.refused_estop_resets;
    else
      latch_.local = false;
  }
  if (!(latch_ == before)) ++latch_version_;
}

CommandOrigin SafetySupervisor::origin_of(const CommandInput& c) const noexcept {
  return command_origin({controller_session_, controller_writer_}, c.session_id, c.writer);
}

// The controlling session's id from another writer: counted once per distinct seq.
void SafetySupervisor::count_foreign_writer(const CommandView& v, const CommandInput& c) noexcept {
  if (!v.foreign_writer || (counted_foreign_writer_ && last_foreign_writer_seq_ == c.seq)) return;
  ++counters_.rejected_foreign_writer;
  counted_foreign_writer_ = true;
  last_foreign_writer_seq_ = c.seq;
}

void SafetySupervisor::update_control(const SafetyInput& in, CommandView& v) noexcept {
  const CommandInput& c = in.command;
  const std::int64_t now = in.now_mono_ns;
  session_ended_event_ = false;
  session_timeout_event_ = false;
  v.present = c.present && c.session_id != 0 && std::isfinite(c.age_s);
  if (v.present) {
    v.rx_ns = now - static_cast<std::int64_t>(c.age_s * 1e9);
    v.fresh = c.age_s <= cfg_.command_stale_s;
    v.value_status = check_command_values(c, cfg_.command_limits);
  }
  if (controller_session_ != 0) {
    if (in.estop.ended_session_id == controller_session_) {
      controller_session_ = 0;
      session_ended_event_ = true;
    } else {
      if (v.present && origin_of(c) == CommandOrigin::kController &&
          v.rx_ns > controller_last_rx_ns_)
        controller_last_rx_ns_ = v.rx_ns;
      if (elapsed_s(now, controller_last_rx_ns_) > cfg_.session_timeout_s) {
        controller_session_ = 0;
        session_timeout_event_ = true;
      }
    }
  }
  const CommandOrigin origin = origin_of(c);
  v.own = v.present && (origin == CommandOrigin::kFree || origin == CommandOrigin::kController);
  v.foreign_writer = v.present && origin == CommandOrigin::kForeignWriter;
  v.foreign = v.present && !v.own;
  count_foreign_writer(v, c);
  if (v.foreign && !v.foreign_writer &&
      !(counted_foreign_ && last_foreign_session_ == c.session_id && last_foreign_seq_ == c.seq)) {
    ++counters_.rejected_foreign_commands;
    counted_foreign_ = true;
    last_foreign_session_ = c.session_id;
    last_foreign_seq_ = c.seq;
  }
  if (v.present && v.value_status != SafetyReason::kNone &&
      !(counted_invalid_ && last_invalid_session_ == c.session_id && last_invalid_seq_ == c.seq)) {
    ++counters_.invalid_commands;
    counted_invalid_ = true;
    last_invalid_session_ = c.session_id;
    last_invalid_seq_ = c.seq;
  }
}
}  // namespace satyrr::robot::safety_reference
