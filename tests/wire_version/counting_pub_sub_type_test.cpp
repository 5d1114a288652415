// CountingPubSubType: a sample whose bytes do not decode is counted and refused, never a crash.
#include "satyrr/dds/counting_pub_sub_type.hpp"

#include <gtest/gtest.h>
#include <satyrr_hello/HelloPubSubTypes.h>
#include <satyrr_msgs/TeleopCommandPubSubTypes.h>

#include <atomic>
#include <cstring>
#include <satyrr_msgs/wire.hpp>
#include <stdexcept>

namespace satyrr::dds {
namespace {

namespace msg = satyrr::wire;
using eprosima::fastrtps::rtps::SerializedPayload_t;

msg::TeleopCommand sample_command() {
  msg::TeleopCommand c;
  c.header().session_id(0x5E55);
  c.header().seq(42);
  c.mode(msg::COMMAND_MODE_VELOCITY);
  c.forward_velocity_mps(0.5);
  c.arm_request(true);
  return c;
}

// SerializedPayload_t owns its buffer and has no safe copy: filled in place.
template <class PubSubType, class Msg>
void serialise(const Msg& m, SerializedPayload_t& p) {
  PubSubType t;
  Msg copy = m;
  p.reserve(t.m_typeSize);
  ASSERT_TRUE(t.serialize(&copy, &p));
}

TEST(CountingPubSubType, when_a_valid_sample_arrives_expect_it_decoded_and_nothing_counted) {
  std::atomic<std::uint64_t> failures{0};
  CountingPubSubType<msg::TeleopCommandPubSubType> type(&failures);
  SerializedPayload_t p;
  serialise<msg::TeleopCommandPubSubType>(sample_command(), p);
  msg::TeleopCommand out;
  EXPECT_TRUE(type.deserialize(&p, &out));
  EXPECT_EQ(out.header().seq(), 42U);
  EXPECT_EQ(out.forward_velocity_mps(), 0.5);
  EXPECT_EQ(failures.load(), 0U);
}

TEST(CountingPubSubType, when_a_truncated_sample_arrives_expect_refused_and_counted) {
  std::atomic<std::uint64_t> failures{0};
  CountingPubSubType<msg::TeleopCommandPubSubType> type(&failures);
  SerializedPayload_t p;
  serialise<msg::TeleopCommandPubSubType>(sample_command(), p);
  const std::uint32_t full = p.length;
  msg::TeleopCommand out;
  // An older, shorter layout under the same type name; and every shorter cut of it.
  for (std::uint32_t len : {full - 1, full / 2, 8U, 4U, 0U}) {
    p.length = len;
    EXPECT_FALSE(type.deserialize(&p, &out)) << "length " << len;
  }
  EXPECT_EQ(failures.load(), 5U);
}

TEST(CountingPubSubType, when_garbage_arrives_expect_refused_and_counted_without_a_crash) {
  std::atomic<std::uint64_t> failures{0};
  CountingPubSubType<msg::TeleopCommandPubSubType> type(&failures);
  SerializedPayload_t p(64);
  // An encapsulation header no CDR writer produces (kind 0x7F7F), then noise.
  for (std::uint32_t i = 0; i < 64; ++i) p.data[i] = static_cast<unsigned char>(0x7F + 31 * i);
  p.length = 64;
  msg::TeleopCommand out;
  EXPECT_FALSE(type.deserialize(&p, &out));
  EXPECT_EQ(failures.load(), 1U);
}

TEST(CountingPubSubType, when_a_string_length_points_past_the_payload_expect_refused_and_counted) {
  std::atomic<std::uint64_t> failures{0};
  CountingPubSubType<satyrr::hello::ProtocolHelloPubSubType> type(&failures);
  satyrr::hello::ProtocolHello h;
  h.session_id(7);
  h.role("hmi");
  h.software_version("0.1.0");
  SerializedPayload_t p;
  serialise<satyrr::hello::ProtocolHelloPubSubType>(h, p);
  // Encapsulation (4) + session_id (8): the role's length follows; claim 1 GB.
  const std::uint32_t huge = 1U << 30;
  std::memcpy(p.data + 12, &huge, sizeof(huge));
  satyrr::hello::ProtocolHello out;
  EXPECT_FALSE(type.deserialize(&p, &out));
  EXPECT_EQ(failures.load(), 1U);
}

// Any exception out of the generated code (fastddsgen catches only NotEnoughMemoryException)
// is a refused, counted sample.
class ThrowingPubSubType : public msg::TeleopCommandPubSubType {
 public:
  bool deserialize(SerializedPayload_t*, void*) override { throw std::runtime_error("bad sample"); }
};

TEST(CountingPubSubType, when_the_decoder_throws_expect_refused_and_counted) {
  std::atomic<std::uint64_t> failures{0};
  CountingPubSubType<ThrowingPubSubType> type(&failures);
  SerializedPayload_t p;
  serialise<msg::TeleopCommandPubSubType>(sample_command(), p);
  msg::TeleopCommand out;
  EXPECT_FALSE(type.deserialize(&p, &out));
  EXPECT_FALSE(type.deserialize(&p, &out));
  EXPECT_EQ(failures.load(), 2U);
}

TEST(CountingPubSubType, keeps_the_generated_type_name_so_it_matches_the_same_peers) {
  std::atomic<std::uint64_t> failures{0};
  CountingPubSubType<msg::TeleopCommandPubSubType> counting(&failures);
  msg::TeleopCommandPubSubType plain;
  EXPECT_STREQ(counting.getName(), plain.getName());
  EXPECT_EQ(std::string(counting.getName()),
            "satyrr_v" + std::to_string(kWireMajor) + "_msgs::msg::dds_::TeleopCommand_");
}

}  // namespace
}  // namespace satyrr::dds
