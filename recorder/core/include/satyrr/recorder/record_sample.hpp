#pragma once
// One recorded sample as it crosses from a producer (a DDS listener, an agent's loop) to the
// recorder's writer thread: plain data of fixed size, so the producer's push into an SpscRing
// allocates nothing and never blocks. Pure.
#include <cstddef>
#include <cstdint>

#include "satyrr/common/spsc_ring.hpp"

namespace satyrr::recorder {

// The largest serialised sample (encapsulation header included) a slot holds; every
// project type is far smaller (the recorder checks each type's maximum at set-up).
inline constexpr std::size_t kMaxSampleBytes = 488;

struct RecordSample {
  std::int64_t recv_stamp_ns = 0;    // reception, CLOCK_REALTIME of this host
  std::int64_t source_stamp_ns = 0;  // the writer's DDS source stamp (its CLOCK_REALTIME)
  std::uint16_t topic = 0;           // index in the recorder's topic list
  std::uint16_t size = 0;            // bytes used in data
  std::uint8_t data[kMaxSampleBytes];
};

// ~0.5 MiB per producer; at 1 kHz it holds a second of samples while the writer commits.
inline constexpr std::size_t kRecordRingCapacity = 1024;
using RecordRing = SpscRing<RecordSample, kRecordRingCapacity>;

}  // namespace satyrr::recorder
