#include "satyrr/link/link_monitor.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <thread>

#include "satyrr/common/latest_slot.hpp"
#include "satyrr/link/link_format.hpp"
#include "satyrr/link/link_monitor_config_yaml.hpp"

using namespace satyrr::link;

namespace {
constexpr std::int64_t kUs = 1000;
constexpr std::int64_t kMs = 1000 * kUs;

LinkMonitorConfig config() {
  LinkMonitorConfig c;
  c.replay_window = 64;
  return c;
}
}  // namespace

TEST(LinkMonitor, hmi_echo_gives_rtt_offset_and_offset_based_one_way) {
  LinkMonitor hmi(config(), LinkSide::kHmi, 11);
  const std::int64_t offset = 2 * kMs;  // robot clock ahead of the HMI's
  for (std::uint32_t i = 1; i <= 100; ++i) {
    const std::int64_t t1 = 1'000 * kMs + i * kMs;
    EchoStamps e{t1, t1 + 300 * kUs + offset, t1 + 800 * kUs + offset, t1 + 1100 * kUs};
    Arrival a;
    a.session_id = 22;
    a.seq = i;
    a.send_stamp_realtime_ns = e.t3_peer_send_realtime_ns;
    a.receive_stamp_realtime_ns = e.t4_receive_realtime_ns;
    a.receive_mono_ns = t1;
    hmi.rx().on_arrival(a);
    EXPECT_TRUE(hmi.on_echo(11, i, e, t1));
    EXPECT_FALSE(hmi.on_echo(11, i, e, t1))
        << "the same command echoed again is not a new round trip";
    EXPECT_FALSE(hmi.on_echo(12, i + 1000, e, t1)) << "echo of another session";
  }
  hmi.rx().refresh_arrival_summaries();
  hmi.refresh_echo_summaries();
  const LinkReport r = hmi.report();
  EXPECT_EQ(r.echoes, 100U);
  ASSERT_TRUE(r.window.rtt.valid);
  EXPECT_NEAR(r.window.rtt.p50_ms, 0.6, 0.02);
  ASSERT_TRUE(r.window.clock_offset_valid);
  EXPECT_NEAR(r.window.clock_offset_ms, 2.0, 1e-6);
  EXPECT_EQ(r.window.one_way_method, OneWayMethod::kOffsetEstimate);
  // The first state arrived before any echo: 99 one-way samples, each 300 us.
  EXPECT_EQ(r.window.rx.one_way.count, 99U);
  EXPECT_NEAR(r.window.rx.one_way.p50_ms, 0.3, 0.01);
}

TEST(LinkMonitor, robot_negates_the_offset_the_hmi_reports) {
  LinkMonitor robot(config(), LinkSide::kRobot, 22);
  robot.adopt_peer_clock_offset(true, 2.0);  // HMI: robot - hmi = +2 ms
  const LinkSnapshot s = robot.snapshot();
  ASSERT_TRUE(s.clock_offset_valid);
  EXPECT_DOUBLE_EQ(s.clock_offset_ms, -2.0);  // ours: hmi - robot
  EXPECT_FALSE(s.rtt.valid);
  Arrival a;
  a.session_id = 11;
  a.seq = 1;
  a.send_stamp_realtime_ns = 1'000 * kMs;                           // HMI clock
  a.receive_stamp_realtime_ns = 1'000 * kMs + 2 * kMs + 400 * kUs;  // robot clock
  robot.rx().on_arrival(a);
  EXPECT_NEAR(robot.snapshot().rx.one_way.p50_ms, 0.4, 0.01);
}

TEST(LinkMonitor, dds_signals_and_formatters) {
  LinkMonitor m(config(), LinkSide::kRobot, 0);
  m.note_deadline_missed(3);
  m.note_liveliness_lost(1);
  for (std::uint32_t s = 1; s <= 10; ++s) {
    if (s == 4) continue;
    Arrival a;
    a.session_id = 5;
    a.seq = s;
    a.receive_mono_ns = s * kMs;
    m.rx().on_arrival(a);
  }
  const LinkSnapshot s = m.snapshot();
  EXPECT_EQ(s.deadline_missed, 3U);
  EXPECT_EQ(s.liveliness_lost, 1U);
  const std::string line = format_status(s);
  EXPECT_NE(line.find("link[robot] rx 9 lost 1"), std::string::npos) << line;
  EXPECT_NE(line.find("dl 3 ll 1"), std::string::npos) << line;
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const std::string summary = format_summary(m.report());
  EXPECT_NE(summary.find("received 9  lost 1 (10.000% total"), std::string::npos) << summary;
  EXPECT_NE(summary.find("one-way method: none"), std::string::npos) << summary;
}

// Listener, loop and status threads at once: published counters only grow and are
// consistent with each other; the final figures are exact.
TEST(LinkMonitor, three_threads_hand_over_without_tearing) {
  LinkMonitorConfig c = config();
  c.clocks_synchronised = true;
  LinkMonitor m(c, LinkSide::kRobot, 0);
  struct Slot {
    std::int64_t receive_mono_ns;
  };
  satyrr::LatestSlot<Slot> latest;
  constexpr std::uint32_t kN = 100000;
  std::atomic<bool> done{false};
  std::atomic<bool> snapshot_reader_started{false};
  std::thread listener([&] {
    while (!snapshot_reader_started) std::this_thread::yield();  // overlap the three threads
    for (std::uint32_t s = 1; s <= kN; ++s) {
      if (s % 10 == 5) continue;  // 10 % lost
      Arrival a;
      a.session_id = 3;
      a.seq = s;
      a.send_stamp_realtime_ns = s * 10 * kUs;
      a.receive_stamp_realtime_ns = a.send_stamp_realtime_ns + 50 * kUs;
      a.receive_mono_ns = a.receive_stamp_realtime_ns;
      if (should_use(m.rx().on_arrival(a))) latest.write(Slot{a.receive_mono_ns});
    }
    done = true;
  });
  std::thread loop([&] {
    std::int64_t now = 0;
    while (!done) {
      Slot s{};
      const std::uint64_t wc = latest.read(s);
      now = std::max(now, s.receive_mono_ns) + 5 * kUs;
      m.rx().on_use(wc, s.receive_mono_ns, now);
    }
  });
  std::uint64_t last_received = 0;
  int reads = 0;
  snapshot_reader_started = true;
  while (!done) {
    const LinkSnapshot s = m.snapshot();
    EXPECT_GE(s.rx.received, last_received);
    EXPECT_LE(s.rx.lost * 9, s.rx.received + 9);
    last_received = s.rx.received;
    ++reads;
  }
  listener.join();
  loop.join();
  const LinkSnapshot s = m.snapshot();
  EXPECT_EQ(s.rx.received, kN - kN / 10);
  EXPECT_EQ(s.rx.lost, kN / 10);
  EXPECT_EQ(s.rx.max_loss_run, 1U);
  EXPECT_GT(reads, 0);
}

TEST(LinkMonitorConfig, parses_and_rejects_bad_values) {
  using satyrr::config::ConfigError;
  using satyrr::config::ConfigSection;
  auto parse = [](const std::string& y) {
    return parse_link_monitor_config(ConfigSection::load_string(y, "t.yaml").section("link"));
  };
  const LinkMonitorConfig c =
      parse("link:\n  window_s: 4\n  clocks_synchronised: true\n  replay_window: 256\n");
  EXPECT_DOUBLE_EQ(c.window_s, 4.0);
  EXPECT_TRUE(c.clocks_synchronised);
  EXPECT_EQ(c.replay_window, 256U);
  EXPECT_EQ(parse("other: 1\n").sub_windows, 8);  // absent section: defaults
  EXPECT_THROW(parse("link:\n  replay_window: 100\n"), ConfigError);
  EXPECT_THROW(parse("link:\n  window_s: 0\n"), ConfigError);
  EXPECT_THROW(parse("link:\n  window_s: 1\n  publish_period_s: 2\n"), ConfigError);
  EXPECT_THROW(parse("link:\n  windw_s: 1\n"), ConfigError);
}

TEST(LinkMonitorConfig,
     built_in_code_defaults_validate_and_bad_values_are_refused_by_the_monitors) {
  EXPECT_NO_THROW(LinkMonitorConfig{}.validate());
  LinkMonitorConfig c;
  c.replay_window = 100;
  try {
    c.validate();
    FAIL() << "100 is not a power of two";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "link.replay_window: must be a power of two (got 100)");
  }
  c = LinkMonitorConfig{};
  c.sub_windows = 0;
  EXPECT_THROW(StreamMonitor{c}, std::invalid_argument);
  EXPECT_THROW((LinkMonitor{c, LinkSide::kRobot, 1}), std::invalid_argument);
}

TEST(LinkMonitorConfig, latency_min_samples_parsed_with_default_and_range) {
  using satyrr::config::ConfigError;
  using satyrr::config::ConfigSection;
  auto parse = [](const std::string& y) {
    return parse_link_monitor_config(ConfigSection::load_string(y, "t.yaml").section("link"));
  };
  EXPECT_EQ(parse("other: 1\n").latency_min_samples, 100);
  EXPECT_EQ(parse("link:\n  latency_min_samples: 500\n").latency_min_samples, 500);
  EXPECT_THROW(parse("link:\n  latency_min_samples: 0\n"), ConfigError);
  EXPECT_THROW(parse("link:\n  latency_min_samples: 1.5\n"), ConfigError);
}

TEST(LinkMonitor, rtt_window_is_valid_only_with_latency_min_samples_echoes) {
  LinkMonitorConfig c = config();
  c.latency_min_samples = 50;
  LinkMonitor hmi(c, LinkSide::kHmi, 11);
  auto echo = [&](std::uint32_t i) {
    const std::int64_t t1 = 1'000 * kMs + i * kMs;
    hmi.on_echo(11, i, EchoStamps{t1, t1 + 300 * kUs, t1 + 800 * kUs, t1 + 1100 * kUs}, t1);
  };
  for (std::uint32_t i = 1; i <= 49; ++i) echo(i);
  hmi.refresh_echo_summaries();
  EXPECT_FALSE(hmi.snapshot().rtt.valid);
  EXPECT_EQ(hmi.snapshot().rtt.count, 49U);
  echo(50);
  hmi.refresh_echo_summaries();
  EXPECT_TRUE(hmi.snapshot().rtt.valid);
}

TEST(LinkMonitorConfig, seq_plausibility_keys_parsed_with_defaults_and_out_of_range_values_named) {
  using satyrr::config::ConfigError;
  using satyrr::config::ConfigSection;
  auto parse = [](const std::string& y) {
    return parse_link_monitor_config(ConfigSection::load_string(y, "t.yaml").section("link"));
  };
  EXPECT_DOUBLE_EQ(parse("other: 1\n").seq_rate_hz, 1100.0);
  EXPECT_EQ(parse("other: 1\n").seq_margin, 200U);
  const LinkMonitorConfig c = parse("link:\n  seq_rate_hz: 900\n  seq_margin: 50\n");
  EXPECT_DOUBLE_EQ(c.seq_rate_hz, 900.0);
  EXPECT_EQ(c.seq_margin, 50U);
  try {
    parse("link:\n  seq_rate_hz: 0\n");
    FAIL() << "a rate of 0 would refuse every advance";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("t.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("seq_rate_hz"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse("link:\n  seq_margin: 0\n"), ConfigError);
  LinkMonitorConfig bad;
  bad.seq_rate_hz = -1.0;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}
