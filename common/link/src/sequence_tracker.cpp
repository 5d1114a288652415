#include "satyrr/link/sequence_tracker.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace satyrr::link {

SequenceTracker::SequenceTracker(std::uint32_t replay_window)
    : window_(replay_window), mask_(replay_window - 1), bits_((replay_window + 63) / 64, 0) {
  if (replay_window < 64 || (replay_window & mask_) != 0) {
    throw std::invalid_argument("SequenceTracker: replay_window must be a power of two >= 64");
  }
}

bool SequenceTracker::seen(std::uint32_t seq) const noexcept {
  const std::uint32_t k = seq & mask_;
  return (bits_[k / 64] >> (k % 64)) & 1U;
}
void SequenceTracker::mark(std::uint32_t seq) noexcept {
  const std::uint32_t k = seq & mask_;
  bits_[k / 64] |= std::uint64_t{1} << (k % 64);
}
void SequenceTracker::unmark(std::uint32_t seq) noexcept {
  const std::uint32_t k = seq & mask_;
  bits_[k / 64] &= ~(std::uint64_t{1} << (k % 64));
}

bool SequenceTracker::before_start(std::uint32_t seq) const noexcept {
  return advanced_ < window_ && static_cast<std::int32_t>(seq - start_seq_) < 0;
}

void SequenceTracker::close_run() noexcept {
  final_max_run_ = std::max(final_max_run_, run_);
  run_ = 0;
}

// `seq` leaves the window: a miss there is final.
void SequenceTracker::exit_slot(std::uint32_t seq) noexcept {
  if (!before_start(seq)) {
    if (seen(seq)) {
      close_run();
    } else {
      ++run_;
    }
  }
  unmark(seq);
}

SeqEvent SequenceTracker::on_seq(std::uint32_t seq) noexcept {
  if (!started_) {
    started_ = true;
    highest_ = seq;
    start_seq_ = seq;
    advanced_ = 0;
    std::fill(bits_.begin(), bits_.end(), 0);
    mark(seq);
    ++received_;
    return SeqEvent::kNew;
  }
  const auto d = static_cast<std::int32_t>(seq - highest_);
  if (d > 0) {
    const auto gap = static_cast<std::uint64_t>(d);
    const std::uint64_t exits = std::min<std::uint64_t>(gap, window_);
    // Seqs highest-W+1 .. highest-W+exits leave the window [seq-W+1, seq].
    const std::uint32_t oldest = highest_ - window_ + 1;
    for (std::uint64_t i = 0; i < exits; ++i) exit_slot(oldest + static_cast<std::uint32_t>(i));
    // Seqs that were never inside the window (jump larger than W): missing and final.
    if (gap > window_) run_ += gap - window_;
    lost_ += gap - 1;
    advanced_ = std::min<std::uint64_t>(advanced_ + gap, window_);
    highest_ = seq;
    mark(seq);
    ++received_;
    return SeqEvent::kNew;
  }
  if (d == 0) {
    ++duplicates_;
    return SeqEvent::kDuplicate;
  }
  if (d == std::numeric_limits<std::int32_t>::min() || static_cast<std::uint32_t>(-d) >= window_) {
    ++replayed_;
    return SeqEvent::kReplayed;
  }
  if (seen(seq)) {
    ++duplicates_;
    return SeqEvent::kDuplicate;
  }
  mark(seq);
  ++received_;
  ++reordered_;
  if (!before_start(seq)) --lost_;
  return SeqEvent::kLate;
}

void SequenceTracker::restart() noexcept {
  if (started_) {
    const std::uint32_t run = max_loss_run();
    final_max_run_ = std::max<std::uint64_t>(final_max_run_, run);
  }
  run_ = 0;
  started_ = false;
}

std::uint32_t SequenceTracker::max_loss_run() const noexcept {
  std::uint64_t best = final_max_run_;
  if (started_) {
    std::uint64_t cur = run_;
    const std::uint32_t oldest = highest_ - window_ + 1;
    for (std::uint32_t i = 0; i < window_; ++i) {
      const std::uint32_t s = oldest + i;
      if (before_start(s)) continue;
      if (seen(s)) {
        best = std::max(best, cur);
        cur = 0;
      } else {
        ++cur;
      }
    }
    best = std::max(best, cur);
  }
  return static_cast<std::uint32_t>(
      std::min<std::uint64_t>(best, std::numeric_limits<std::uint32_t>::max()));
}

}  // namespace satyrr::link
