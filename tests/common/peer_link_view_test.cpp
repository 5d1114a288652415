// The peer's LinkStats back into a LinkSnapshot (the reverse of fill_link_stats) and its
// status-line brief: not received, fresh, stale.
#include <gtest/gtest.h>

#include "satyrr/agent/link_publishing.hpp"

namespace satyrr::agent {
namespace {

link::LinkSnapshot sample_snapshot() {
  link::LinkSnapshot s;
  s.side = link::LinkSide::kRobot;
  s.rx.session_id = 77;
  s.rx.received = 1000;
  s.rx.lost = 3;
  s.rx.superseded = 4;
  s.rx.reordered = 5;
  s.rx.duplicates = 6;
  s.rx.foreign_session = 7;
  s.rx.replayed = 8;
  s.rx.max_loss_run = 2;
  s.rx.loss_percent_window = 0.5;
  s.rx.loss_percent_total = 0.3;
  s.rx.one_way = {true, 900, 0.21, 0.45, 0.9, 1.2};
  s.rx.age_at_use = {true, 800, 0.5, 0.9, 1.0, 1.1};
  s.rtt = {true, 50, 0.4, 0.8, 0.9, 1.0};
  s.one_way_method = link::OneWayMethod::kOffsetEstimate;
  s.clock_offset_valid = true;
  s.clock_offset_ms = -0.125;
  s.deadline_missed = 9;
  s.liveliness_lost = 1;
  return s;
}

TEST(PeerLinkView, when_link_stats_round_trip_expect_every_field_back) {
  const link::LinkSnapshot in = sample_snapshot();
  satyrr::wire::LinkStats msg;
  fill_link_stats(in, msg);
  const link::LinkSnapshot out = link_snapshot_of(msg);
  EXPECT_EQ(out.side, in.side);
  EXPECT_EQ(out.rx.session_id, 77U);
  EXPECT_EQ(out.rx.received, 1000U);
  EXPECT_EQ(out.rx.lost, 3U);
  EXPECT_EQ(out.rx.superseded, 4U);
  EXPECT_EQ(out.rx.reordered, 5U);
  EXPECT_EQ(out.rx.duplicates, 6U);
  EXPECT_EQ(out.rx.foreign_session, 7U);
  EXPECT_EQ(out.rx.replayed, 8U);
  EXPECT_EQ(out.rx.max_loss_run, 2U);
  EXPECT_DOUBLE_EQ(out.rx.loss_percent_window, 0.5);
  EXPECT_DOUBLE_EQ(out.rx.loss_percent_total, 0.3);
  EXPECT_TRUE(out.rx.one_way.valid);
  EXPECT_EQ(out.rx.one_way.count, 900U);
  EXPECT_DOUBLE_EQ(out.rx.one_way.p99_ms, 0.45);
  EXPECT_DOUBLE_EQ(out.rx.age_at_use.p50_ms, 0.5);
  EXPECT_DOUBLE_EQ(out.rtt.max_ms, 1.0);
  EXPECT_EQ(out.one_way_method, link::OneWayMethod::kOffsetEstimate);
  EXPECT_TRUE(out.clock_offset_valid);
  EXPECT_DOUBLE_EQ(out.clock_offset_ms, -0.125);
  EXPECT_EQ(out.deadline_missed, 9U);
  EXPECT_EQ(out.liveliness_lost, 1U);
}

TEST(PeerLinkView, when_none_received_expect_unknown_brief) {
  EXPECT_FALSE(peer_link_brief(PeerLinkView{}, 5'000'000'000).known);
}

TEST(PeerLinkView, when_fresh_expect_loss_and_p99_and_not_stale) {
  PeerLinkView v{};
  v.snapshot = sample_snapshot();
  v.rx_mono_ns = 10'000'000'000;
  v.samples = 3;
  const LinkBrief b = peer_link_brief(v, v.rx_mono_ns + 200'000'000);
  EXPECT_TRUE(b.known);
  EXPECT_DOUBLE_EQ(b.loss_percent_window, 0.5);
  EXPECT_DOUBLE_EQ(b.one_way_p99_ms, 0.45);
  EXPECT_FALSE(b.stale);
}

TEST(PeerLinkView, when_older_than_the_stale_limit_expect_stale) {
  PeerLinkView v{};
  v.snapshot = sample_snapshot();
  v.rx_mono_ns = 10'000'000'000;
  v.samples = 3;
  const auto limit_ns = static_cast<std::int64_t>(kPeerLinkStaleS * 1e9);
  EXPECT_FALSE(peer_link_brief(v, v.rx_mono_ns + limit_ns - 1'000'000).stale);
  EXPECT_TRUE(peer_link_brief(v, v.rx_mono_ns + limit_ns + 1'000'000).stale);
}

}  // namespace
}  // namespace satyrr::agent
