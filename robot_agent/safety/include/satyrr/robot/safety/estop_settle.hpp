#pragma once
// ESTOPPED's settle then cut (SAFETY.md "Stop categories"): a controlled stop at the e-stop
// profile while balancing, then (ramp done, standing still) the body lowered, then damped once
// it settled low; damped after estop_max_stop_s regardless, and at once on a fault, a fall or
// the controller not ready. Entered from a damped state it stays damped; once damped it never
// balances again inside ESTOPPED. Pure.
#include <cstdint>

#include "satyrr/robot/safety/safety_config.hpp"

namespace satyrr::robot::safety {

// The stop ramp counts as done once its deceleration is below this (and its speed below
// standstill): a wheel speed that dips through zero mid-ramp is not a stop.
constexpr double kRampDoneAccelMps2 = 0.1;

struct SettleInput {
  std::int64_t now_ns = 0;
  bool standstill = false;  // |measured speed| < standstill_speed_mps
  bool ramp_done = false;   // the stop ramp's speed and deceleration near zero
  bool height_settled = false;
  bool fault = false;
  bool fallen = false;
  bool ready = false;
};

class EstopSettle {
 public:
  // Entering ESTOPPED; `balancing`: the motors were balancing.
  void begin(bool balancing, std::int64_t now_ns) noexcept {
    balancing_ = balancing;
    lowering_ = false;
    entered_ns_ = now_ns;
  }
  // Every step while ESTOPPED and latched (the step of entry included).
  void step(const SettleInput& in, const SafetyConfig& cfg) noexcept;

  bool balancing() const noexcept { return balancing_; }
  bool lowering() const noexcept { return balancing_ && lowering_; }

 private:
  bool balancing_ = false;
  bool lowering_ = false;
  std::int64_t entered_ns_ = 0;
};

}  // namespace satyrr::robot::safety
