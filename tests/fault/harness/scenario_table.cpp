#include <sstream>

#include "scenario.hpp"

namespace satyrr::fault {
namespace {

Scenario loss(const char* name, Direction d, double pct, Expect e, double start = 0.0,
              double dur = -1.0) {
  Scenario s;
  s.name = name;
  s.kind = FaultKind::kLoss;
  s.direction = d;
  s.loss_percent = pct;
  s.expect = e;
  s.start_s = start;
  s.duration_s = dur;
  if (dur > 0.0) s.run_s = start + dur + 5.0;
  return s;
}

Scenario delay(const char* name, Direction d, double ms, double jitter_ms, Expect e,
               double start = 0.0, double dur = -1.0) {
  Scenario s;
  s.name = name;
  s.kind = FaultKind::kDelay;
  s.direction = d;
  s.delay.delay_ms = ms;
  s.delay.jitter_ms = jitter_ms;
  s.expect = e;
  s.start_s = start;
  s.duration_s = dur;
  if (dur > 0.0) s.run_s = start + dur + 5.0;
  return s;
}

std::vector<Scenario> build() {
  std::vector<Scenario> t;
  Scenario base;
  base.name = "baseline";
  t.push_back(base);
  t.push_back(loss("loss_1pct_both", Direction::kBoth, 1.0, Expect::kTeleoperated));
  t.push_back(loss("loss_10pct_both", Direction::kBoth, 10.0, Expect::kTeleoperated));
  // Degraded while it lasts, then back to teleoperated after the supervisor's recovery hold.
  t.push_back(loss("loss_30pct_both", Direction::kBoth, 30.0, Expect::kDegraded, 1.0, 6.0));
  t.push_back(loss("loss_10pct_command_only", Direction::kCommand, 10.0, Expect::kTeleoperated));
  Scenario blackout;
  blackout.name = "blackout_2s";
  blackout.kind = FaultKind::kBlackout;
  blackout.start_s = 3.0;
  blackout.duration_s = 2.0;
  blackout.run_s = 11.0;
  blackout.expect = Expect::kSafeStopThenRearm;
  t.push_back(blackout);
  t.push_back(delay("delay_5ms_command", Direction::kCommand, 5.0, 1.0, Expect::kTeleoperated));
  t.push_back(delay("delay_20ms_command", Direction::kCommand, 20.0, 4.0, Expect::kTeleoperated));
  t.push_back(
      delay("delay_50ms_command", Direction::kCommand, 50.0, 10.0, Expect::kDegraded, 1.0, 6.0));
  t.push_back(delay("delay_20ms_state", Direction::kState, 20.0, 4.0, Expect::kTeleoperated));
  t.push_back(delay("delay_10ms_symmetric", Direction::kBoth, 10.0, 0.0, Expect::kTeleoperated));
  Scenario reorder;
  reorder.name = "reorder_5pct_command";
  reorder.kind = FaultKind::kReorder;
  reorder.direction = Direction::kCommand;
  reorder.delay.delay_ms = 1.0;
  reorder.delay.reorder_percent = 5.0;
  reorder.delay.reorder_extra_ms = 3.0;
  t.push_back(reorder);
  Scenario dup;
  dup.name = "duplicate_10pct_command";
  dup.kind = FaultKind::kDuplicate;
  dup.direction = Direction::kCommand;
  dup.delay.duplicate_percent = 10.0;
  t.push_back(dup);
  // Commands need ~2.1 Mbit/s on the wire (1 kHz x ~263 B): 1.5 Mbit/s starves them.
  Scenario cap;
  cap.name = "bandwidth_1500kbit_command";
  cap.kind = FaultKind::kBandwidth;
  cap.direction = Direction::kCommand;
  cap.rate_kbit = 1500.0;
  cap.tbf_latency_ms = 10.0;
  cap.expect = Expect::kDegraded;
  cap.start_s = 1.0;  // after discovery: a starved link also starves discovery's reliable traffic
  t.push_back(cap);
  return t;
}

}  // namespace

const std::vector<Scenario>& scenario_table() {
  static const std::vector<Scenario> table = build();
  return table;
}

std::string describe_fault(const Scenario& s) {
  std::ostringstream o;
  const char* dir = s.direction == Direction::kCommand ? "cmd"
                    : s.direction == Direction::kState ? "state"
                                                       : "both";
  switch (s.kind) {
    case FaultKind::kNone:
      o << "none";
      break;
    case FaultKind::kLoss:
      o << "loss " << s.loss_percent << "% " << dir;
      break;
    case FaultKind::kBlackout:
      o << "blackout " << s.duration_s << "s both";
      break;
    case FaultKind::kDelay:
      o << "delay " << s.delay.delay_ms << "+-" << s.delay.jitter_ms << "ms " << dir;
      break;
    case FaultKind::kReorder:
      o << "reorder " << s.delay.reorder_percent << "% +" << s.delay.reorder_extra_ms << "ms "
        << dir;
      break;
    case FaultKind::kDuplicate:
      o << "dup " << s.delay.duplicate_percent << "% " << dir;
      break;
    case FaultKind::kBandwidth:
      o << "tbf " << s.rate_kbit << "kbit " << dir;
      break;
  }
  if (!s.whole_run()) o << " @" << s.start_s << "s";
  return o.str();
}

std::string describe_expect(Expect e) {
  switch (e) {
    case Expect::kTeleoperated:
      return "teleoperated";
    case Expect::kDegraded:
      return "degraded,recovers";
    case Expect::kSafeStopThenRearm:
      return "safe_stop,rearm";
  }
  return "?";
}

}  // namespace satyrr::fault
