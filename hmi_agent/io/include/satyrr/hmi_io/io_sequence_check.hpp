#pragma once
// Sequence numbers of the I/O controller's sensor datagrams (IOCONTROLLER_PROTOCOL.md):
// which datagram is the newest, what was lost, and when the controller has started a new
// stream (rebooted). uint32 serial-number arithmetic (RFC 1982): d = int32(seq - newest),
// so 0xFFFFFFFF -> 0 is one step forward. Accounting is satyrr::link::SequenceTracker's.
//   0 < d <= kMaxForwardJump      new: the newest (a gap d - 1 counts as lost)
//   otherwise, after epoch_silence_s without a new datagram:
//                                 a new stream epoch (the controller rebooted and counts
//                                 from 1 again): used, counted in epochs
//   -W < d <= 0                   late (reordered or repeated, W = kWindow): counted, not
//                                 used; a late one fills its gap in the loss count
//   otherwise (far behind, or ahead by more than kMaxForwardJump)
//                                 rejected: counted, not used (one garbage seq such as
//                                 0xFFFFFFFF cannot capture the stream)
// A controller that reboots faster than epoch_silence_s has its datagrams rejected until
// epoch_silence_s has passed since the last one used; then the new stream is accepted. (A
// datagram of the old stream delayed past the silence and the reboot would look like a
// forward jump within the new epoch; on the controller's LAN that cannot happen.)
// Pure: the time comes in as an argument. No allocation after construction.
#include <cstdint>

#include "satyrr/link/sequence_tracker.hpp"

namespace satyrr::hmi_io {

enum class IoSeqVerdict : std::uint8_t { kNew, kNewEpoch, kLate, kRejected };

class IoSequenceCheck {
 public:
  static constexpr std::uint32_t kWindow = 64;
  // 65 s at the protocol's 1 kHz: a larger forward step within one stream is not believed.
  static constexpr std::uint32_t kMaxForwardJump = 1U << 16;

  explicit IoSequenceCheck(double epoch_silence_s);

  IoSeqVerdict on_seq(std::uint32_t seq, std::int64_t now_mono_ns) noexcept;

  std::uint64_t lost() const noexcept { return tracker_.lost(); }
  std::uint64_t late() const noexcept { return tracker_.reordered() + tracker_.duplicates(); }
  std::uint64_t rejected() const noexcept { return rejected_; }
  std::uint64_t epochs() const noexcept { return epochs_; }  // new epochs after the first stream
  bool started() const noexcept { return tracker_.started(); }
  std::uint32_t newest() const noexcept { return tracker_.highest(); }

 private:
  link::SequenceTracker tracker_{kWindow};
  std::int64_t epoch_silence_ns_;
  std::int64_t last_new_mono_ns_ = 0;
  std::uint64_t rejected_ = 0;
  std::uint64_t epochs_ = 0;
};

}  // namespace satyrr::hmi_io
