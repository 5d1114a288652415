// Serialised size and serialisation / deserialisation time of the two streams, TeleopCommand
// (1 kHz) and RobotState (833 Hz): Fast DDS's generated PubSubTypes (fastddsgen, Fast CDR,
// into a preallocated payload, what a DataWriter / DataReader calls) and CycloneDDS's
// idlc-generated ops (dds_stream_write / dds_stream_read, the codec under its serdata, no
// allocation). Each call is timed on its own with CLOCK_MONOTONIC; the clock read's own cost
// is printed first (p50/p99/p99.9/max; the tail is the machine's preemption, not the codec). Also
// prints whether both produce the same bytes (XCDR1, little endian).
//   wire_codec_bench [calls]
#include <satyrr_msgs/RobotStatePubSubTypes.h>
#include <satyrr_msgs/TeleopCommandPubSubTypes.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <satyrr_msgs/wire.hpp>
#include <vector>

#include "satyrr/common/clock.hpp"
#include "satyrr/interop/wire_samples.hpp"

// CycloneDDS's C types and CDR stream codec (tests/interop generates the types from idl/).
#include <dds/ddsi/ddsi_cdrstream.h>

#include "RobotState.h"
#include "TeleopCommand.h"
#include "satyrr_cyclone_wire.hpp"

namespace {

namespace msg = satyrr::wire;
namespace cy = satyrr::cyclone;
using eprosima::fastrtps::rtps::SerializedPayload_t;

constexpr std::uint32_t kXcdr1 = 1;  // CycloneDDS's CDR_ENC_VERSION_1
constexpr std::uint32_t kEncapsulationBytes = 4;

volatile std::uint64_t g_sink = 0;  // keeps the timed calls from being optimised away

struct Figures {
  std::int64_t p50_ns;
  std::int64_t p99_ns;
  std::int64_t p999_ns;
  std::int64_t max_ns;
};

Figures figures(std::vector<std::int64_t>& ns) {
  std::sort(ns.begin(), ns.end());
  auto q = [&](double p) {
    return ns[static_cast<std::size_t>(p * static_cast<double>(ns.size() - 1))];
  };
  return {q(0.5), q(0.99), q(0.999), ns.back()};
}

template <class F>
Figures time_calls(std::size_t n, F&& call) {
  std::vector<std::int64_t> ns(n);
  for (std::size_t i = 0; i < n / 10; ++i) call();  // warm caches and branch predictors
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t t0 = satyrr::mono_now_ns();
    call();
    const std::int64_t t1 = satyrr::mono_now_ns();
    ns[i] = t1 - t0;
  }
  return figures(ns);
}

void print(const char* what, const Figures& f) {
  std::printf("  %-22s p50 %5lld  p99 %5lld  p99.9 %6lld  max %7lld ns\n", what,
              static_cast<long long>(f.p50_ns), static_cast<long long>(f.p99_ns),
              static_cast<long long>(f.p999_ns), static_cast<long long>(f.max_ns));
}

template <class PubSubType, class Msg, class CycloneMsg>
void bench(const char* name, Msg sample, const dds_topic_descriptor_t& desc, std::size_t n) {
  PubSubType type;
  SerializedPayload_t payload(type.m_typeSize);
  type.serialize(&sample, &payload);
  const std::uint32_t cdr_bytes = payload.length - kEncapsulationBytes;

  // CycloneDDS reads Fast DDS's bytes (after the encapsulation header) and writes them back.
  CycloneMsg c{};
  dds_istream_t is;
  dds_istream_init(&is, cdr_bytes, payload.data + kEncapsulationBytes, kXcdr1);
  dds_stream_read(&is, reinterpret_cast<char*>(&c), desc.m_ops);
  dds_ostream_t os;
  dds_ostream_init(&os, 1024, kXcdr1);
  dds_stream_write(&os, reinterpret_cast<const char*>(&c), desc.m_ops);
  const bool same = os.m_index == cdr_bytes &&
                    std::memcmp(os.m_buffer, payload.data + kEncapsulationBytes, cdr_bytes) == 0;

  std::printf(
      "%s: CDR %u B + %u B encapsulation = %u B on the wire (Fast DDS max %u B); "
      "CycloneDDS re-serialises Fast DDS's bytes %s\n",
      name, cdr_bytes, kEncapsulationBytes, payload.length, type.m_typeSize,
      same ? "identically" : "DIFFERENTLY");

  Msg out;
  print("fastdds serialize", time_calls(n, [&] {
          type.serialize(&sample, &payload);
          g_sink = g_sink + payload.length;
        }));
  print("fastdds deserialize", time_calls(n, [&] {
          type.deserialize(&payload, &out);
          g_sink = g_sink + out.header().seq();
        }));
  print("cyclone stream_write", time_calls(n, [&] {
          os.m_index = 0;
          dds_stream_write(&os, reinterpret_cast<const char*>(&c), desc.m_ops);
          g_sink = g_sink + os.m_index;
        }));
  CycloneMsg back{};
  print("cyclone stream_read", time_calls(n, [&] {
          dds_istream_init(&is, cdr_bytes, payload.data + kEncapsulationBytes, kXcdr1);
          dds_stream_read(&is, reinterpret_cast<char*>(&back), desc.m_ops);
          g_sink = g_sink + back.header.seq;
        }));
  dds_ostream_fini(&os);
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t n =
      argc > 1 ? static_cast<std::size_t>(std::strtoull(argv[1], nullptr, 10)) : 200'000;
  const Figures clock = time_calls(n, [] {});
  std::printf(
      "wire_codec_bench: %zu calls each; times include one clock read, itself p50 %lld ns p99 %lld "
      "ns\n",
      n, static_cast<long long>(clock.p50_ns), static_cast<long long>(clock.p99_ns));
  bench<msg::TeleopCommandPubSubType, msg::TeleopCommand, cy::TeleopCommand>(
      "TeleopCommand", satyrr::interop::sample_command(), cy::TeleopCommand_desc, n);
  bench<msg::RobotStatePubSubType, msg::RobotState, cy::RobotState>(
      "RobotState", satyrr::interop::sample_state(), cy::RobotState_desc, n);
  return 0;
}
