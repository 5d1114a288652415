#pragma once
// Exact per-session accounting of a uint32 sequence stream (wraps at 2^32).
//
// d = int32(seq - highest) in serial-number arithmetic (RFC 1982):
//   d > 0            new: lost += d - 1 (the gap), highest = seq
//   d == 0           duplicate
//   -W < d < 0       in the window of W = replay_window seqs behind highest: duplicate when
//                    already seen, else reordered (late): fills its gap, lost -= 1
//   d <= -W          replayed (an old sequence number; counted, not used)
// A bitmap of the last W seqs (slot = seq mod W, W a power of two so it survives the wrap)
// records which arrived. A gap is final once it leaves the window; consecutive-loss runs are
// measured over final gaps plus, in max_loss_run(), the gaps still in the window.
// Seqs before the first one seen (a late joiner) are not counted as lost; if one of them
// arrives late it counts as received and reordered.
// A forward jump of up to 2^31 - 1 is taken as loss. Counters accumulate over restart().
// Single-threaded, no allocation after construction.
#include <cstdint>
#include <vector>

namespace satyrr::link {

enum class SeqEvent : std::uint8_t { kNew, kLate, kDuplicate, kReplayed };

class SequenceTracker {
 public:
  explicit SequenceTracker(std::uint32_t replay_window);

  SeqEvent on_seq(std::uint32_t seq) noexcept;
  // New session: forget the sequence space (open gaps stay counted as lost), keep counters.
  void restart() noexcept;

  std::uint64_t received() const noexcept { return received_; }  // new + late
  std::uint64_t lost() const noexcept { return lost_; }
  std::uint64_t reordered() const noexcept { return reordered_; }
  std::uint64_t duplicates() const noexcept { return duplicates_; }
  std::uint64_t replayed() const noexcept { return replayed_; }
  // Longest run of consecutive missing seqs, final and still open. O(W): call at a bounded rate.
  std::uint32_t max_loss_run() const noexcept;
  bool started() const noexcept { return started_; }
  std::uint32_t highest() const noexcept { return highest_; }

 private:
  bool seen(std::uint32_t seq) const noexcept;
  void mark(std::uint32_t seq) noexcept;
  void unmark(std::uint32_t seq) noexcept;
  bool before_start(std::uint32_t seq) const noexcept;
  void exit_slot(std::uint32_t seq) noexcept;
  void close_run() noexcept;

  std::uint32_t window_;
  std::uint32_t mask_;
  std::vector<std::uint64_t> bits_;
  bool started_ = false;
  std::uint32_t highest_ = 0;
  std::uint32_t start_seq_ = 0;
  std::uint64_t advanced_ = 0;  // seqs advanced since start (saturating at window_)
  std::uint64_t run_ = 0;       // run of final misses contiguous with the window's oldest edge
  std::uint64_t final_max_run_ = 0;

  std::uint64_t received_ = 0;
  std::uint64_t lost_ = 0;
  std::uint64_t reordered_ = 0;
  std::uint64_t duplicates_ = 0;
  std::uint64_t replayed_ = 0;
};

}  // namespace satyrr::link
