#include "satyrr/robot/safety/checkin_watch.hpp"

#include "satyrr/robot/safety/hold_timer.hpp"

namespace satyrr::robot::safety {

void CheckinWatch::update(std::uint64_t session, const OperatorInput& op) noexcept {
  if (session != session_) {
    session_ = session;
    rx_ns_ = kNone;
  }
  if (session != 0 && op.checkin_present && op.checkin_session_id == session &&
      op.checkin_rx_mono_ns > rx_ns_)
    rx_ns_ = op.checkin_rx_mono_ns;
}

bool CheckinWatch::checked_in(std::int64_t now_ns, double timeout_s) const noexcept {
  return session_ != 0 && rx_ns_ >= 0 && elapsed_s(now_ns, rx_ns_) <= timeout_s;
}

}  // namespace satyrr::robot::safety
