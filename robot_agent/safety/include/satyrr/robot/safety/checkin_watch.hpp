#pragma once
// The e-stop check-in (SAFETY.md "E-stop check-in"): the newest OperatorControl arrival of the
// session whose check-ins count (the controlling session's; nobody controls: the session whose
// command the loop sees). Another session's samples never refresh it. Pure.
#include <cstdint>

#include "satyrr/robot/safety/safety_io.hpp"

namespace satyrr::robot::safety {

class CheckinWatch {
 public:
  // `session`: whose check-ins count this step (0: nobody's).
  void update(std::uint64_t session, const OperatorInput& op) noexcept;
  // A check-in of that session arrived within timeout_s.
  bool checked_in(std::int64_t now_ns, double timeout_s) const noexcept;

 private:
  static constexpr std::int64_t kNone = -1;
  std::uint64_t session_ = 0;
  std::int64_t rx_ns_ = kNone;  // its newest check-in's arrival
};

}  // namespace satyrr::robot::safety
