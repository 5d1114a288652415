// recorder::RecordTap, the agent edges' feed of their own recording, without DDS: a sample
// serialised into the record slot is byte for byte what the generated PubSubType puts on the
// wire and lands in the bag with its stamps; record() allocates nothing in a loop step (the
// allocation counter of tests/support is linked in, so its malloc/new interpose ours); an
// off tap records nothing; a full ring drops and counts.
#include "satyrr/recorder/record_tap.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>
#include <satyrr_msgs/RobotStatePubSubTypes.h>

#include <cstring>
#include <satyrr_msgs/wire.hpp>
#include <thread>
#include <vector>

#include "satyrr/recorder/bag_reader.hpp"
#include "satyrr/recorder/project_topics.hpp"
#include "satyrr/recorder/recorder.hpp"
#include "satyrr/testing/alloc_counter.h"
#include "satyrr/testing/process.hpp"
#include "satyrr/topics/topic_table.hpp"

namespace {

using namespace satyrr::recorder;
namespace w = satyrr::wire;

std::vector<BagTopic> bag_topics() {
  std::vector<BagTopic> out;
  for (const auto& t : project_topics())
    out.push_back({satyrr::topics::resolve(t.name, satyrr::topics::kDefaultRobotName), t.type,
                   "- history: 1\n", t.idl_definition});
  return out;
}

w::RobotState state_sample(std::uint32_t seq) {
  w::RobotState m;
  m.header().session_id(0x1234'5678'9abc'def0ULL);
  m.header().seq(seq);
  m.header().send_stamp_realtime_ns(1'700'000'000'000'000'000LL + seq);
  m.velocity_mps(0.25 + seq * 1e-3);
  m.pitch_rad(-0.01);
  m.wheel_torque_nm({1.5, -1.5});
  m.safety_reason(7);
  return m;
}

std::vector<std::uint8_t> wire_bytes(w::RobotState m) {
  w::RobotStatePubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  EXPECT_TRUE(type.serialize(&m, &payload));
  return {payload.data, payload.data + payload.length};
}

RecorderConfig config(const std::string& dir) {
  RecorderConfig c;
  c.bag.dir = dir + "/bag";
  c.batch_period_s = 0.05;
  return c;
}

std::uint64_t step_allocations() {
  SatyrrAllocCounts c{};
  satyrr_alloc_counter_read(&c);
  return c.step_allocations;
}

TEST(RecordTap,
     samples_recorded_in_loop_steps_allocate_nothing_and_are_the_wire_bytes_with_their_stamps) {
  const std::string dir = satyrr::testing::make_temp_dir("record_tap");
  constexpr std::uint32_t kSamples = 600;
  std::uint64_t allocations = 0;
  {
    Recorder rec(config(dir), bag_topics());
    RecordTap<w::RobotStatePubSubType> tap(rec,
                                           satyrr::topics::dds_name(satyrr::topics::kRobotState));
    ASSERT_TRUE(tap.on());
    rec.start();
    std::thread loop([&] {
      std::vector<w::RobotState> msgs;
      for (std::uint32_t i = 1; i <= kSamples; ++i) msgs.push_back(state_sample(i));
      satyrr_loop_step_begin();  // the first step may initialise lazily
      ASSERT_TRUE(tap.record(msgs[0], 11, 10));
      satyrr_loop_step_end();
      const std::uint64_t before = step_allocations();
      for (std::uint32_t i = 1; i < kSamples; ++i) {
        satyrr_loop_step_begin();
        const bool pushed = tap.record(msgs[i], 11 + i, 10 + i);
        satyrr_loop_step_end();
        ASSERT_TRUE(pushed) << i;
        if (i % 200 == 0)
          std::this_thread::sleep_for(std::chrono::milliseconds(60));  // the writer drains
      }
      allocations = step_allocations() - before;
      // Positive control: the counter sees an allocation in a step of this thread.
      const std::uint64_t control = step_allocations();
      satyrr_loop_step_begin();
      msgs.reserve(msgs.capacity() + 64);
      satyrr_loop_step_end();
      EXPECT_GT(step_allocations(), control) << "the allocation counter is not interposed";
    });
    loop.join();
    rec.stop();
    for (const auto& c : rec.counts()) {
      EXPECT_EQ(c.received,
                c.topic == satyrr::topics::dds_name(satyrr::topics::kRobotState) ? kSamples : 0U)
          << c.topic;
      EXPECT_EQ(c.written, c.received) << c.topic;
      EXPECT_EQ(c.dropped_ring + c.dropped_write, 0U) << c.topic;
    }
  }
  EXPECT_EQ(allocations, 0U) << "RecordTap::record allocated in a loop step";

  BagReader r;
  std::string error;
  ASSERT_TRUE(r.open(dir + "/bag", error)) << error;
  std::uint32_t n = 0;
  ASSERT_TRUE(r.for_each(
      [&](const BagMessage& m) {
        ++n;
        EXPECT_EQ(r.topics()[m.topic].name, satyrr::topics::dds_name(satyrr::topics::kRobotState));
        EXPECT_EQ(m.recv_stamp_ns, static_cast<std::int64_t>(10 + n));
        EXPECT_EQ(m.source_stamp_ns, static_cast<std::int64_t>(9 + n));
        const std::vector<std::uint8_t> expected = wire_bytes(state_sample(n));
        EXPECT_EQ(std::vector<std::uint8_t>(m.data, m.data + m.size), expected) << "sample " << n;
        return true;
      },
      error))
      << error;
  EXPECT_EQ(n, kSamples);
}

TEST(RecordTap, an_off_tap_records_nothing) {
  RecordTap<w::RobotStatePubSubType> tap;
  EXPECT_FALSE(tap.on());
  EXPECT_FALSE(tap.record(state_sample(1), 1, 1));
}

TEST(RecordTap, a_tap_of_a_topic_the_recording_does_not_have_is_a_setup_error) {
  const std::string dir = satyrr::testing::make_temp_dir("record_tap_unknown");
  Recorder rec(config(dir), bag_topics());
  EXPECT_THROW((RecordTap<w::RobotStatePubSubType>(rec, "satyrr/no_such_topic")), std::logic_error);
}

TEST(RecordTap, a_full_ring_drops_and_counts_the_samples_it_cannot_take) {
  const std::string dir = satyrr::testing::make_temp_dir("record_tap_full");
  Recorder rec(config(dir), bag_topics());
  RecordTap<w::RobotStatePubSubType> tap(rec,
                                         satyrr::topics::dds_name(satyrr::topics::kRobotState));
  // Not started: nobody drains the ring.
  std::uint32_t pushed = 0;
  for (std::uint32_t i = 1; i <= kRecordRingCapacity + 5; ++i)
    pushed += tap.record(state_sample(i), i, i) ? 1 : 0;
  EXPECT_EQ(pushed, kRecordRingCapacity);
  for (const auto& c : rec.counts()) {
    if (c.topic != satyrr::topics::dds_name(satyrr::topics::kRobotState)) continue;
    EXPECT_EQ(c.received, kRecordRingCapacity + 5);
    EXPECT_EQ(c.dropped_ring, 5U);
  }
}

}  // namespace
