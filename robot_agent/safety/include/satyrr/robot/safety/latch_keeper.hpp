#pragma once
// The e-stop latch in the loop: each authority latches on its own input and resets only its
// own latch, on a rising edge of its reset input, once its cause is gone (a reset edge while
// the cause persists is refused and counted). Every change bumps the version the status thread
// saves by (persistence::EstopLatchSaver). Pure, no allocation.
#include <cstdint>

#include "satyrr/robot/safety/estop_latch.hpp"
#include "satyrr/robot/safety/safety_io.hpp"
#include "satyrr/robot/safety/supervisor_start.hpp"

namespace satyrr::robot::safety {

class LatchKeeper {
 public:
  // A start that differs from the store (rewrite_store) is reported as a change.
  explicit LatchKeeper(const SupervisorStart& start) noexcept
      : latch_(start.latch), version_(start.rewrite_store ? 1 : 0) {}

  void update(const EstopInput& e) noexcept;
  // The step's outputs were filled: later changes are reported as changes again.
  void reported() noexcept { reported_version_ = version_; }

  const EstopLatch& latch() const noexcept { return latch_; }
  bool latched() const noexcept { return latch_.latched(); }
  std::uint64_t version() const noexcept { return version_; }
  bool changed() const noexcept { return version_ != reported_version_; }
  std::uint64_t refused_resets() const noexcept { return refused_resets_; }

 private:
  EstopLatch latch_;
  std::uint64_t version_ = 0;
  std::uint64_t reported_version_ = 0;
  bool prev_hmi_reset_ = true;  // "held" until seen low: a reset held at start does not act
  bool prev_local_reset_ = true;
  std::uint64_t refused_resets_ = 0;
};

}  // namespace satyrr::robot::safety
