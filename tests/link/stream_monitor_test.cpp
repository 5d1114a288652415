#include "satyrr/link/stream_monitor.hpp"

#include <gtest/gtest.h>

#include <cstdint>

using namespace satyrr::link;

namespace {
constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kT0 = 1'000'000 * kMs;  // arbitrary epoch for the stamps

LinkMonitorConfig sync_config() {
  LinkMonitorConfig c;
  c.clocks_synchronised = true;
  c.replay_window = 64;
  c.session_silence_s = 0.5;
  return c;
}

// Sample `seq` of `session`, sent at t = seq ms, arriving `latency_ms` later.
Arrival sample(std::uint64_t session, std::uint32_t seq, std::int64_t latency_ns = 1 * kMs) {
  Arrival a;
  a.session_id = session;
  a.seq = seq;
  a.send_stamp_realtime_ns = kT0 + seq * kMs;
  a.sample_stamp_realtime_ns = a.send_stamp_realtime_ns;
  a.receive_stamp_realtime_ns = a.send_stamp_realtime_ns + latency_ns;
  a.receive_mono_ns = a.receive_stamp_realtime_ns - kT0;
  return a;
}
}  // namespace

TEST(StreamMonitor, when_first_session_arrives_expect_it_adopted_and_used) {
  StreamMonitor m(sync_config());
  EXPECT_EQ(m.on_arrival(sample(7, 1)), ArrivalVerdict::kUseNewSession);
  EXPECT_EQ(m.on_arrival(sample(7, 2)), ArrivalVerdict::kUse);
  EXPECT_EQ(m.current_session(), 7U);
  EXPECT_EQ(m.snapshot().session_id, 7U);
  EXPECT_EQ(m.snapshot().received, 2U);
}

TEST(StreamMonitor, verdicts_tell_late_duplicate_and_replayed_samples_apart) {
  StreamMonitor m(sync_config());
  for (std::uint32_t s = 1; s <= 100; ++s) {
    if (s != 98) m.on_arrival(sample(7, s));
  }
  EXPECT_EQ(m.on_arrival(sample(7, 98)), ArrivalVerdict::kLate);
  EXPECT_EQ(m.on_arrival(sample(7, 100)), ArrivalVerdict::kDuplicate);
  EXPECT_EQ(m.on_arrival(sample(7, 5)), ArrivalVerdict::kReplayed);
  const StreamStats s = m.snapshot();
  EXPECT_EQ(s.received, 100U);
  EXPECT_EQ(s.lost, 0U);
  EXPECT_EQ(s.reordered, 1U);
  EXPECT_EQ(s.duplicates, 1U);
  EXPECT_EQ(s.replayed, 1U);
  EXPECT_FALSE(should_use(ArrivalVerdict::kLate));
}

TEST(StreamMonitor, when_another_session_talks_expect_counted_and_not_used) {
  StreamMonitor m(sync_config());
  m.on_arrival(sample(7, 1));
  m.on_arrival(sample(7, 2));
  EXPECT_EQ(m.on_arrival(sample(9, 3)), ArrivalVerdict::kForeignSession);
  EXPECT_EQ(m.on_arrival(sample(0, 4)), ArrivalVerdict::kForeignSession);  // 0 is never valid
  EXPECT_EQ(m.on_arrival(sample(7, 3)), ArrivalVerdict::kUse);
  const StreamStats s = m.snapshot();
  EXPECT_EQ(s.foreign_session, 2U);
  EXPECT_EQ(s.received, 3U);
  EXPECT_EQ(s.session_id, 7U);
}

TEST(StreamMonitor, when_current_session_silent_long_enough_expect_new_one_adopted) {
  StreamMonitor m(sync_config());
  m.on_arrival(sample(7, 1));  // arrives at mono 2 ms
  Arrival early = sample(9, 1);
  early.receive_mono_ns = 2 * kMs + 499 * kMs;  // silent 499 ms < 500 ms
  EXPECT_EQ(m.on_arrival(early), ArrivalVerdict::kForeignSession);
  Arrival late = sample(9, 2);
  late.receive_mono_ns = 2 * kMs + 500 * kMs;
  EXPECT_EQ(m.on_arrival(late), ArrivalVerdict::kUseNewSession);
  EXPECT_EQ(m.current_session(), 9U);
  // The old session is now the foreign one.
  Arrival old = sample(7, 2);
  old.receive_mono_ns = late.receive_mono_ns + kMs;
  EXPECT_EQ(m.on_arrival(old), ArrivalVerdict::kForeignSession);
  EXPECT_EQ(m.snapshot().foreign_session, 2U);
}

TEST(StreamMonitor, when_silence_rule_disabled_expect_only_requested_session_adopted) {
  LinkMonitorConfig c = sync_config();
  c.session_silence_s = 0.0;
  StreamMonitor m(c);
  m.on_arrival(sample(7, 1));
  Arrival much_later = sample(9, 1);
  much_later.receive_mono_ns += 3600LL * 1000 * kMs;
  EXPECT_EQ(m.on_arrival(much_later), ArrivalVerdict::kForeignSession);
  m.request_session(9);
  much_later.seq = 2;
  EXPECT_EQ(m.on_arrival(much_later), ArrivalVerdict::kUseNewSession);
  EXPECT_EQ(m.current_session(), 9U);
}

TEST(StreamMonitor, superseded_counts_writes_the_loop_never_saw_and_age_is_measured) {
  StreamMonitor m(sync_config());
  // Loop uses write 1, then 2, then 5 (3 and 4 overwritten), then 5 again, then 6.
  m.on_use(1, 0, 1 * kMs);
  m.on_use(2, 1 * kMs, 2 * kMs);
  m.on_use(5, 3 * kMs, 5 * kMs);
  m.on_use(5, 3 * kMs, 7 * kMs);
  m.on_use(6, 7 * kMs, 8 * kMs);
  m.on_use(0, 0, 9 * kMs);  // nothing written yet would read 0: ignored
  m.refresh_use_summaries();
  const UseStats u = m.use_stats();
  EXPECT_EQ(u.superseded, 2U);
  EXPECT_EQ(u.uses, 5U);
  EXPECT_EQ(u.repeated_uses, 1U);
  ASSERT_TRUE(u.age_at_use.valid);
  EXPECT_EQ(u.age_at_use.count, 5U);
  EXPECT_NEAR(u.age_at_use.max_ms, 4.0, 1e-9);  // the repeated use: 7 - 3 ms
  EXPECT_NEAR(u.age_at_use.p50_ms, 1.0, 0.05);  // ages 1,1,2,4,1
  EXPECT_EQ(m.snapshot().superseded, 2U);
}

TEST(StreamMonitor, when_first_use_sees_write_three_expect_two_superseded) {
  StreamMonitor m(sync_config());
  m.on_use(3, 0, kMs);
  EXPECT_EQ(m.use_stats().superseded, 2U);
}

TEST(StreamMonitor, when_clocks_synchronised_expect_one_way_from_stamps) {
  StreamMonitor m(sync_config());
  for (std::uint32_t s = 1; s <= 100; ++s) m.on_arrival(sample(7, s, (s % 2 ? 1 : 3) * kMs));
  m.refresh_arrival_summaries();
  const ArrivalStats a = m.arrival_stats();
  EXPECT_EQ(a.one_way_method, OneWayMethod::kSynchronisedClocks);
  ASSERT_TRUE(a.one_way.valid);
  EXPECT_EQ(a.one_way.count, 100U);
  EXPECT_NEAR(a.one_way.p50_ms, 1.0, 0.04);
  EXPECT_NEAR(a.one_way.max_ms, 3.0, 1e-9);
}

TEST(StreamMonitor, when_clocks_not_synchronised_expect_offset_applied_or_nothing) {
  LinkMonitorConfig c = sync_config();
  c.clocks_synchronised = false;
  StreamMonitor m(c);
  // Peer clock runs 5 ms ahead: its send stamps read 5 ms late; raw difference is 1 - 5 ms.
  auto skewed = [](std::uint32_t s) {
    Arrival a = sample(7, s, 1 * kMs);
    a.send_stamp_realtime_ns += 5 * kMs;
    return a;
  };
  m.on_arrival(skewed(1));
  m.refresh_arrival_summaries();
  EXPECT_EQ(m.arrival_stats().one_way_method, OneWayMethod::kNone);
  EXPECT_FALSE(m.arrival_stats().one_way.valid);
  m.set_clock_offset(ClockOffset{true, 5 * kMs, 2 * kMs});
  for (std::uint32_t s = 2; s <= 50; ++s) m.on_arrival(skewed(s));
  m.refresh_arrival_summaries();
  const ArrivalStats a = m.arrival_stats();
  EXPECT_EQ(a.one_way_method, OneWayMethod::kOffsetEstimate);
  EXPECT_EQ(a.one_way.count, 49U);
  EXPECT_NEAR(a.one_way.p50_ms, 1.0, 0.04);
}

TEST(StreamMonitor, window_loss_forgets_old_gaps_total_keeps_them) {
  LinkMonitorConfig c = sync_config();
  c.window_s = 1.0;
  c.sub_windows = 10;
  StreamMonitor m(c);
  // 1 kHz for 3 s; 10 of the first 1000 lost, none after.
  for (std::uint32_t s = 1; s <= 3000; ++s) {
    if (s <= 1000 && s % 100 == 50) continue;
    m.on_arrival(sample(7, s));
    if (s == 1000) {
      const StreamStats w = m.snapshot();
      EXPECT_NEAR(w.loss_percent_window, 1.0, 0.15);
    }
  }
  const StreamStats s = m.snapshot();
  EXPECT_EQ(s.lost, 10U);
  EXPECT_DOUBLE_EQ(s.loss_percent_window, 0.0);
  EXPECT_NEAR(s.loss_percent_total, 100.0 * 10 / 3000, 1e-9);
}

// A window p99 over a handful of samples is their maximum: it counts (valid) only once
// the window holds latency_min_samples.
TEST(StreamMonitor, one_way_window_is_valid_only_with_latency_min_samples) {
  LinkMonitorConfig c = sync_config();
  c.latency_min_samples = 500;
  StreamMonitor m(c);
  for (std::uint32_t s = 1; s <= 499; ++s) m.on_arrival(sample(7, s, (s == 1 ? 90 : 1) * kMs));
  m.refresh_arrival_summaries();
  ArrivalStats a = m.arrival_stats();
  EXPECT_FALSE(a.one_way.valid) << "499 samples";
  EXPECT_EQ(a.one_way.count, 499U);
  EXPECT_TRUE(a.one_way_total.valid) << "the lifetime total is not gated";
  m.on_arrival(sample(7, 500));
  m.refresh_arrival_summaries();
  a = m.arrival_stats();
  EXPECT_TRUE(a.one_way.valid) << "500 samples";
  EXPECT_NEAR(a.one_way.p99_ms, 1.0, 0.04) << "one late sample is not the p99 of 500";
  EXPECT_NEAR(a.one_way.max_ms, 90.0, 1e-9);
}

namespace {
satyrr::WriterId writer(std::uint8_t participant, std::uint8_t entity) {
  satyrr::WriterId w;
  w.guid[0] = participant;
  w.guid[15] = entity;
  return w;
}
Arrival from(const satyrr::WriterId& w, Arrival a) {
  a.writer = w;
  return a;
}
}  // namespace

TEST(StreamMonitorAuthority,
     when_another_writer_sends_the_followed_session_expect_counted_and_stream_unaffected) {
  StreamMonitor m(sync_config());
  const auto hmi = writer(1, 3);
  const auto intruder = writer(2, 3);
  EXPECT_EQ(m.on_arrival(from(hmi, sample(7, 1))), ArrivalVerdict::kUseNewSession);
  EXPECT_EQ(m.on_arrival(from(hmi, sample(7, 2))), ArrivalVerdict::kUse);
  // The intruder copies the session id with a higher seq: not used, and the real stream's
  // next samples are still new (not "replayed" behind the intruder's seq).
  EXPECT_EQ(m.on_arrival(from(intruder, sample(7, 50))), ArrivalVerdict::kForeignWriter);
  EXPECT_EQ(m.on_arrival(from(intruder, sample(7, 3))), ArrivalVerdict::kForeignWriter);
  EXPECT_EQ(m.on_arrival(from(hmi, sample(7, 3))), ArrivalVerdict::kUse);
  EXPECT_EQ(m.on_arrival(from(hmi, sample(7, 4))), ArrivalVerdict::kUse);
  const StreamStats s = m.snapshot();
  EXPECT_EQ(s.foreign_writer, 2U);
  EXPECT_EQ(s.received, 4U);
  EXPECT_EQ(s.replayed, 0U);
  EXPECT_EQ(s.duplicates, 0U);
  EXPECT_EQ(s.lost, 0U);
  EXPECT_TRUE(m.current_writer() == hmi);
}

TEST(StreamMonitorAuthority,
     when_the_followed_session_goes_silent_expect_another_writer_of_it_never_adopted) {
  StreamMonitor m(sync_config());
  EXPECT_EQ(m.on_arrival(from(writer(1, 3), sample(7, 1))), ArrivalVerdict::kUseNewSession);
  Arrival late = from(writer(2, 3), sample(7, 2000));  // 2 s later: the session was silent
  EXPECT_EQ(m.on_arrival(late), ArrivalVerdict::kForeignWriter);
  EXPECT_EQ(m.current_session(), 7U);
  EXPECT_EQ(m.on_arrival(from(writer(1, 3), sample(7, 2001))), ArrivalVerdict::kUse);
}

TEST(StreamMonitorAuthority,
     when_seq_jumps_100000_within_1_ms_expect_implausible_and_the_stream_unaffected) {
  StreamMonitor m(sync_config());  // seq_rate_hz 1100, seq_margin 200
  EXPECT_EQ(m.on_arrival(sample(7, 1)), ArrivalVerdict::kUseNewSession);
  Arrival jump = sample(7, 2);
  jump.seq = 100'002;  // arrives 1 ms after seq 1
  EXPECT_EQ(m.on_arrival(jump), ArrivalVerdict::kImplausibleSeq);
  EXPECT_EQ(m.on_arrival(sample(7, 2)), ArrivalVerdict::kUse);
  EXPECT_EQ(m.on_arrival(sample(7, 3)), ArrivalVerdict::kUse);
  const StreamStats s = m.snapshot();
  EXPECT_EQ(s.implausible_seq, 1U);
  EXPECT_EQ(s.lost, 0U) << "the jump opened no gap";
  EXPECT_EQ(s.replayed, 0U);
}

TEST(StreamMonitorAuthority,
     when_the_jump_fits_the_rate_plus_margin_expect_used_and_one_more_rejected) {
  LinkMonitorConfig c = sync_config();
  c.seq_rate_hz = 1000.0;
  c.seq_margin = 100;
  StreamMonitor m(c);
  Arrival a = sample(7, 1);
  EXPECT_EQ(m.on_arrival(a), ArrivalVerdict::kUseNewSession);
  // 10 ms later: 100 + 1000 * 0.010 = 110 seqs allowed.
  Arrival ok = a;
  ok.receive_mono_ns += 10 * kMs;
  ok.seq = 1 + 110;
  Arrival too_far = ok;
  too_far.seq = 1 + 111;
  EXPECT_EQ(m.on_arrival(too_far), ArrivalVerdict::kImplausibleSeq);
  EXPECT_EQ(m.on_arrival(ok), ArrivalVerdict::kUse);
}

TEST(StreamMonitorAuthority,
     when_the_real_stream_returns_after_a_5_s_blackout_expect_its_next_sample_used) {
  StreamMonitor m(sync_config());
  for (std::uint32_t seq = 1; seq <= 100; ++seq) m.on_arrival(sample(7, seq));
  // 5 s of blackout (the HMI kept counting): seq 5100 arrives 5 s after seq 100.
  EXPECT_EQ(m.on_arrival(sample(7, 5100)), ArrivalVerdict::kUse);
  EXPECT_EQ(m.snapshot().implausible_seq, 0U);
  EXPECT_EQ(m.snapshot().lost, 4999U);
}
