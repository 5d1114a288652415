#include "satyrr/robot/safety/operator_intake.hpp"

namespace satyrr::robot::safety {

OperatorIntake::Entry& OperatorIntake::entry_for(const WriterId& writer, bool& found) noexcept {
  Entry* oldest = &table_[0];
  for (Entry& e : table_) {
    if (e.used && e.writer == writer) {
      found = true;
      return e;
    }
  }
  for (Entry& e : table_) {
    if (!e.used) {
      found = false;
      return e;
    }
    if (e.last_rx_mono_ns < oldest->last_rx_mono_ns) oldest = &e;
  }
  found = false;
  return *oldest;
}

OperatorVerdict OperatorIntake::on_arrival(const OperatorArrival& a,
                                           const ControlBinding& control) noexcept {
  OperatorVerdict v;
  v.controller = from_controller(control, a.session_id, a.writer);
  v.estop_assertion = a.estop;
  bool found = false;
  Entry& e = entry_for(a.writer, found);
  v.reset_request = found && e.session_id == a.session_id && e.reset_count != a.estop_reset_count;
  e = Entry{true, a.writer, a.session_id, a.estop_reset_count, a.rx_mono_ns};
  v.rejected =
      a.session_ended && !v.controller && control.bound() && a.session_id == control.session_id;
  if (v.rejected) ++rejected_;
  return v;
}

}  // namespace satyrr::robot::safety
