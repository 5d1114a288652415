// PeerTable: the peers seen on the hello topic, compatible when their protocol major is ours.
#include "satyrr/peers/peer_table.hpp"

#include <gtest/gtest.h>

namespace satyrr::peers {
namespace {

constexpr std::uint64_t kOwn = 0x1111;

PeerHello hello(std::uint64_t session, std::string_view role, std::uint32_t major,
                std::uint32_t minor = 0) {
  return PeerHello{session, std::string(role), major, minor, "0.1.0"};
}

TEST(PeerTable, when_a_peer_of_our_major_says_hello_expect_it_listed_compatible_and_alive) {
  PeerTable t(1, kOwn);
  EXPECT_TRUE(t.on_hello(hello(0xA, kRoleHmi, 1, 3)));
  ASSERT_EQ(t.count(), 1U);
  EXPECT_EQ(t.peer(0).hello.role, "hmi");
  EXPECT_EQ(t.peer(0).hello.protocol_minor, 3U);
  EXPECT_EQ(t.peer(0).hello.software_version, "0.1.0");
  EXPECT_TRUE(t.peer(0).compatible);
  EXPECT_TRUE(t.peer(0).alive);
  EXPECT_FALSE(t.only_incompatible(kRoleHmi));
}

TEST(PeerTable, when_only_a_peer_of_another_major_says_hello_expect_incompatible_and_gate_closed) {
  PeerTable t(1, kOwn);
  t.on_hello(hello(0xA, kRoleHmi, 2));
  ASSERT_EQ(t.count(), 1U);
  EXPECT_FALSE(t.peer(0).compatible);
  EXPECT_TRUE(t.only_incompatible(kRoleHmi));
  EXPECT_FALSE(t.only_incompatible(kRoleRobot));  // no robot seen: no evidence
  EXPECT_EQ(format_incompatible(t), "peer hmi v2 INCOMPATIBLE");
}

TEST(PeerTable, when_no_peer_said_hello_expect_no_gate_and_nothing_to_report) {
  PeerTable t(1, kOwn);
  EXPECT_FALSE(t.only_incompatible(kRoleHmi));
  EXPECT_EQ(format_incompatible(t), "");
}

TEST(PeerTable,
     when_a_compatible_hmi_joins_an_incompatible_one_expect_gate_open_and_only_the_other_named) {
  PeerTable t(1, kOwn);
  t.on_hello(hello(0xA, kRoleHmi, 2));
  t.on_hello(hello(0xB, kRoleHmi, 1));
  EXPECT_FALSE(t.only_incompatible(kRoleHmi));
  EXPECT_EQ(format_incompatible(t), "peer hmi v2 INCOMPATIBLE");
  // The compatible one leaves: only the incompatible one is alive again.
  EXPECT_TRUE(t.on_gone(0xB));
  EXPECT_FALSE(t.peer(1).alive);
  EXPECT_TRUE(t.only_incompatible(kRoleHmi));
}

TEST(PeerTable, when_the_incompatible_peer_leaves_expect_gate_open_and_it_kept_as_not_alive) {
  PeerTable t(1, kOwn);
  t.on_hello(hello(0xA, kRoleHmi, 0));
  EXPECT_TRUE(t.on_gone(0xA));
  EXPECT_FALSE(t.on_gone(0xA));  // already gone
  EXPECT_FALSE(t.only_incompatible(kRoleHmi));
  ASSERT_EQ(t.count(), 1U);
  EXPECT_FALSE(t.peer(0).alive);
  EXPECT_EQ(format_incompatible(t), "");
  EXPECT_TRUE(t.on_hello(hello(0xA, kRoleHmi, 0)));  // back again: a change
  EXPECT_TRUE(t.peer(0).alive);
}

TEST(PeerTable, when_the_same_hello_repeats_expect_no_change_and_one_entry) {
  PeerTable t(3, kOwn);
  EXPECT_TRUE(t.on_hello(hello(0xA, kRoleRobot, 3)));
  EXPECT_FALSE(t.on_hello(hello(0xA, kRoleRobot, 3)));
  EXPECT_TRUE(t.on_hello(hello(0xA, kRoleRobot, 3, 1)));  // a new minor is a change
  EXPECT_EQ(t.count(), 1U);
}

TEST(PeerTable, when_own_hello_or_session_zero_arrives_expect_ignored) {
  PeerTable t(1, kOwn);
  EXPECT_FALSE(t.on_hello(hello(kOwn, kRoleRobot, 1)));
  EXPECT_FALSE(t.on_hello(hello(0, kRoleHmi, 2)));
  EXPECT_EQ(t.count(), 0U);
}

TEST(PeerTable, when_more_peers_than_capacity_expect_the_rest_counted_as_dropped) {
  PeerTable t(1, kOwn);
  for (std::uint64_t s = 1; s <= PeerTable::kMaxPeers + 3; ++s)
    t.on_hello(hello(0x100 + s, kRoleHmi, 2));
  EXPECT_EQ(t.count(), PeerTable::kMaxPeers);
  EXPECT_EQ(t.dropped(), 3U);
}

TEST(PeerTable, when_several_incompatible_peers_expect_each_named) {
  PeerTable t(2, kOwn);
  t.on_hello(hello(0xA, kRoleHmi, 1));
  t.on_hello(hello(0xB, kRoleRobot, 3));
  EXPECT_EQ(format_incompatible(t), "peer hmi v1 INCOMPATIBLE, peer robot v3 INCOMPATIBLE");
  EXPECT_EQ(protocol_name(2, 0), "v2.0");
}

}  // namespace
}  // namespace satyrr::peers
