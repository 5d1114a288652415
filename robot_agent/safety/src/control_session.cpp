#include "satyrr/robot/safety/control_session.hpp"

#include <cmath>

#include "satyrr/robot/safety/authority_rule.hpp"
#include "satyrr/robot/safety/command_check.hpp"
#include "satyrr/robot/safety/hold_timer.hpp"

namespace satyrr::robot::safety {

CommandVerdict ControlSession::update(const SafetyInput& in, const SafetyConfig& cfg) noexcept {
  const CommandInput& c = in.command;
  const std::int64_t now = in.now_mono_ns;
  CommandVerdict v;
  v.present = c.present && c.session_id != 0 && std::isfinite(c.age_s);
  if (v.present) {
    v.rx_ns = now - static_cast<std::int64_t>(c.age_s * 1e9);
    v.fresh = c.age_s <= cfg.command_stale_s;
    v.value_status = check_command_values(c, cfg.command_limits);
  }
  if (session_ != 0) {
    if (in.estop.ended_session_id == session_) {
      session_ = 0;
      v.session_ended = true;
    } else {
      if (v.present &&
          command_origin(binding(), c.session_id, c.writer) == CommandOrigin::kController &&
          v.rx_ns > last_rx_ns_)
        last_rx_ns_ = v.rx_ns;
      if (elapsed_s(now, last_rx_ns_) > cfg.session_timeout_s) {
        session_ = 0;
        v.session_timed_out = true;
      }
    }
  }
  const CommandOrigin origin = command_origin(binding(), c.session_id, c.writer);
  v.own = v.present && (origin == CommandOrigin::kFree || origin == CommandOrigin::kController);
  v.foreign_writer = v.present && origin == CommandOrigin::kForeignWriter;
  v.foreign = v.present && !v.own;
  if (v.foreign_writer)
    foreign_writer_.count(0, c.seq);
  else if (v.foreign)
    foreign_.count(c.session_id, c.seq);
  if (v.present && v.value_status != SafetyReason::kNone) invalid_.count(c.session_id, c.seq);
  return v;
}

void ControlSession::bind(const CommandInput& c, std::int64_t rx_ns) noexcept {
  session_ = c.session_id;
  writer_ = c.writer;
  last_rx_ns_ = rx_ns;
}

bool ControlSession::stale(std::int64_t now_ns, const SafetyConfig& cfg) const noexcept {
  return elapsed_s(now_ns, last_rx_ns_) > cfg.command_stale_s;
}

}  // namespace satyrr::robot::safety
