// satyrr_monitor's participant reads every topic it shows and creates no DataWriter at all.
// Positive control: the same count sees a writer that a plain participant creates.
#include <gtest/gtest.h>
#include <satyrr_msgs/TeleopCommandPubSubTypes.h>

#include <satyrr_msgs/wire.hpp>

#include "monitor_dds_edge.hpp"
#include "satyrr/topics/topic_table.hpp"

namespace {

satyrr::dds::DdsConfig loopback_config() {
  satyrr::dds::DdsConfig c;
  c.profiles_file = SATYRR_PROFILES_FILE;
  c.participant_profile = "satyrr_loopback";
  c.domain_id = SATYRR_TEST_DOMAIN_ID;
  return c;
}

TEST(MonitorReadOnly, when_monitor_edge_is_built_expect_four_readers_and_no_writer) {
  satyrr::monitor::MonitorDdsEdge edge(loopback_config());
  EXPECT_EQ(edge.writer_count(), 0U);
  EXPECT_EQ(edge.reader_count(), 4U) << "RobotState, TeleopCommand, HmiState, LinkStats";
}

TEST(MonitorReadOnly, when_a_participant_creates_a_writer_expect_the_count_to_see_it) {
  satyrr::dds::Participant p(loopback_config(), "satyrr_positive_control", 7);
  EXPECT_EQ(p.writer_count(), 0U);
  p.writer<satyrr::wire::TeleopCommandPubSubType>(satyrr::topics::kTeleopCommand);
  EXPECT_EQ(p.writer_count(), 1U);
}

}  // namespace
