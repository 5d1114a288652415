// kill -9 of satyrr_record mid-run: the bag opens, passes PRAGMA integrity_check and holds at
// least every message of the last batch it committed (metadata.yaml is rewritten after each
// commit, so its message_count is what was committed by then).
#include <csignal>
#include <thread>

#include "recording_fixture.hpp"

namespace {

using namespace satyrr::recorder::testing;

TEST(Recording,
     when_the_recorder_is_killed_with_sigkill_expect_a_readable_bag_up_to_the_last_batch) {
  const std::string dir = satyrr::testing::make_temp_dir("recording_kill9");
  const std::string bag = dir + "/run";
  const int domain = SATYRR_TEST_DOMAIN_ID;
  auto rec = start_recorder(dir, bag, domain);
  auto robot = start_robot(dir, domain, 12);
  auto hmi = start_hmi(dir, domain, 10);
  std::this_thread::sleep_for(std::chrono::seconds(6));
  rec->signal(SIGKILL);
  const auto rc = rec->wait(10);
  ASSERT_TRUE(rc.has_value());
  EXPECT_EQ(*rc, 128 + SIGKILL);
  hmi->wait(30);
  robot->wait(30);

  const YAML::Node meta = YAML::LoadFile(bag + "/metadata.yaml")["rosbag2_bagfile_information"];
  const auto committed = meta["message_count"].as<std::uint64_t>();
  EXPECT_GT(committed, 3000U) << "the recorder committed less than a few seconds";
  satyrr::recorder::BagReader r;
  std::string error;
  ASSERT_TRUE(r.open(bag, error)) << error;
  for (const auto& f : r.files()) EXPECT_EQ(integrity_check(f), "ok") << f;
  std::uint64_t total = 0;
  for (const auto& [name, n] : rows_per_topic(bag)) total += n;
  EXPECT_GE(total, committed);
  for (const auto& t : meta["topics_with_message_count"]) {
    const auto name = t["topic_metadata"]["name"].as<std::string>();
    EXPECT_GE(rows_per_topic(bag).at(name), t["message_count"].as<std::uint64_t>()) << name;
  }
}

}  // namespace
