#include "satyrr/hmi_io/io_sequence_check.hpp"

#include <cmath>
#include <stdexcept>

namespace satyrr::hmi_io {

IoSequenceCheck::IoSequenceCheck(double epoch_silence_s)
    : epoch_silence_ns_(static_cast<std::int64_t>(std::llround(epoch_silence_s * 1e9))) {
  if (!(epoch_silence_s > 0.0) || !std::isfinite(epoch_silence_s)) {
    throw std::invalid_argument("iocontroller: epoch_silence_s must be > 0");
  }
}

IoSeqVerdict IoSequenceCheck::on_seq(std::uint32_t seq, std::int64_t now_mono_ns) noexcept {
  if (!tracker_.started()) {
    tracker_.on_seq(seq);
    last_new_mono_ns_ = now_mono_ns;
    return IoSeqVerdict::kNew;
  }
  const std::uint32_t ahead = seq - tracker_.highest();  // mod 2^32
  const std::uint32_t behind = tracker_.highest() - seq;
  if (ahead != 0 && ahead <= kMaxForwardJump) {
    tracker_.on_seq(seq);
    last_new_mono_ns_ = now_mono_ns;
    return IoSeqVerdict::kNew;
  }
  // Not a step forward after a silence: the sender started again (even when its new
  // numbers happen to lie just behind the old stream's newest).
  if (now_mono_ns - last_new_mono_ns_ > epoch_silence_ns_) {
    tracker_.restart();
    tracker_.on_seq(seq);
    last_new_mono_ns_ = now_mono_ns;
    ++epochs_;
    return IoSeqVerdict::kNewEpoch;
  }
  if (behind < kWindow) {  // includes a repeat of the newest (behind == 0)
    tracker_.on_seq(seq);
    return IoSeqVerdict::kLate;
  }
  ++rejected_;
  return IoSeqVerdict::kRejected;
}

}  // namespace satyrr::hmi_io
