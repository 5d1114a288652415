#pragma once
// Where a component of the bottom layer hands the samples it writes or takes when somebody
// above wants them (an agent's own recording: recorder::SinkTap), without knowing who: the
// hello exchange records through one. record() runs on the producer's thread and must not
// block, allocate or throw; it returns false when the sample was not kept.
#include <cstdint>

namespace satyrr {

template <typename Msg>
class SampleSink {
 public:
  virtual ~SampleSink() = default;
  virtual bool record(const Msg& m, std::int64_t recv_stamp_ns,
                      std::int64_t source_stamp_ns) noexcept = 0;
};

}  // namespace satyrr
