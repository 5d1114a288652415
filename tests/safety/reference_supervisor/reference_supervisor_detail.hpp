#pragma once
// FROZEN REFERENCE (tests only), see reference_supervisor.hpp.
// Private to the supervisor's translation units (safety_supervisor.cpp and the supervisor_*.cpp
// files it is split into): timing helpers, state classes and the per-step view of the command.
#include <cstdint>

#include "reference_supervisor.hpp"

namespace satyrr::robot::safety_reference {
namespace supervisor_detail {

inline double elapsed_s(std::int64_t now_ns, std::int64_t since_ns) noexcept {
  return static_cast<double>(now_ns - since_ns) * 1e-9;
}

// Starts (or keeps) a timer while `cond` holds; returns true once it held for hold_s.
inline bool held_for(bool cond, std::int64_t now_ns, std::int64_t& since_ns,
                     double hold_s) noexcept {
  if (!cond) {
    since_ns = -1;
    return false;
  }
  if (since_ns < 0) since_ns = now_ns;
  return elapsed_s(now_ns, since_ns) >= hold_s;
}

// The stop ramp counts as done once its deceleration is below this (and its speed below
// standstill): a wheel speed that dips through zero mid-ramp is not a stop.
constexpr double kRampDoneAccelMps2 = 0.1;

inline bool is_active_state(SafetyState s) noexcept {
  return s == SafetyState::kBalancing || s == SafetyState::kTeleoperated ||
         s == SafetyState::kDegraded || s == SafetyState::kSafeStop;
}

inline bool is_driving_state(SafetyState s) noexcept {
  return s == SafetyState::kTeleoperated || s == SafetyState::kDegraded;
}

}  // namespace supervisor_detail

// The copy of command_check.hpp (reference_command_check.cpp).
SafetyReason check_command_values(const CommandInput& c, const CommandLimits& limits) noexcept;
bool command_near_zero(const CommandInput& c, const ArmConfig& arm) noexcept;

struct SafetySupervisor::CommandView {
  bool present = false;
  bool fresh = false;           // age within command_stale_s
  bool own = false;             // nobody holds control, or this session does
  bool foreign = false;         // another session holds control
  bool foreign_writer = false;  // the controlling session's id from another writer
  SafetyReason value_status = SafetyReason::kNone;
  std::int64_t rx_ns = 0;
};

}  // namespace satyrr::robot::safety_reference
