#include "satyrr/robot/loop/robot_loop.hpp"

#include <cmath>

namespace satyrr::robot {

LoopPeriod loop_period_from_rate(double rate_hz) noexcept {
  const auto ns = static_cast<std::int64_t>(std::llround(1e9 / rate_hz));
  return {ns, static_cast<double>(ns) * 1e-9};
}

LoopPeriod loop_period_from_seconds(double period_s) noexcept {
  return {static_cast<std::int64_t>(std::llround(period_s * 1e9)), period_s};
}

safety::LinkInput link_input(const link::LinkSnapshot& s) noexcept {
  safety::LinkInput l;
  l.loss_valid = s.rx.received + s.rx.lost >= kLinkLossMinSamples;
  l.loss_percent_window = s.rx.loss_percent_window;
  l.latency_valid = s.rx.one_way.valid;
  l.latency_p99_ms = s.rx.one_way.p99_ms;
  return l;
}

namespace {
safety::OperatorNote note_of(const OperatorSample& s) noexcept {
  return {s.session_id, s.writer, s.estop, s.session_ended, s.receive_mono_ns};
}
}  // namespace

const safety::EstopInput& EstopMapping::update(const RobotLoopInputs& in,
                                               const safety::SafetyOutput& last,
                                               std::int64_t now_mono_ns) noexcept {
  safety::OperatorAuthorityInput a;
  a.now_mono_ns = now_mono_ns;
  a.controller_present = in.operator_present;
  a.controller = note_of(in.operator_sample);
  a.assertions = in.estop_assertions;
  a.assertion = note_of(in.estop_assertion);
  a.resets = in.reset_requests;
  a.reset = note_of(in.reset_request);
  a.authenticated_hmis = in.authenticated_hmis;
  a.local_reset = in.local_reset;
  a.latch = last.latch;
  a.control = last.control;
  authority_.update(a, estop_);
  estop_.local_estop = in.local_estop;
  estop_.local_reset = in.local_reset;
  estop_.shutdown = estop_.shutdown || in.shutdown;
  return estop_;
}

const safety::OperatorInput& OperatorMapping::update(const RobotLoopInputs& in) noexcept {
  op_.checkin_present = in.checkin_present;
  op_.checkin_session_id = in.checkin.session_id;
  op_.checkin_rx_mono_ns = in.checkin.receive_mono_ns;
  op_.enable = false;
  if (in.operator_present) {
    const OperatorSample& s = in.operator_sample;
    if (seen_ && s.session_id == enable_session_) op_.enable = s.enable_count != last_enable_count_;
    seen_ = true;
    enable_session_ = s.session_id;
    last_enable_count_ = s.enable_count;
  }
  return op_;
}

}  // namespace satyrr::robot
