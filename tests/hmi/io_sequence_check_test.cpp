// The I/O controller's sensor sequence numbers: wrap-aware (RFC 1982 serial arithmetic on
// uint32), garbage that cannot capture the stream, and a controller reboot accepted as a new
// stream epoch only after the configured silence.
#include "satyrr/hmi_io/io_sequence_check.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "satyrr/common/config_reader.hpp"
#include "satyrr/hmi_io/hmi_setup.hpp"

using satyrr::hmi_io::IoSequenceCheck;
using satyrr::hmi_io::IoSeqVerdict;

namespace {
constexpr std::int64_t kMs = 1'000'000;
constexpr double kSilenceS = 0.5;
}  // namespace

TEST(IoSequenceCheck, when_seq_wraps_from_0xffffffff_to_0_expect_new_without_loss) {
  IoSequenceCheck c(kSilenceS);
  std::int64_t t = 0;
  for (std::uint32_t s = 0xFFFFFFFCu; s != 3u; ++s) {
    EXPECT_EQ(c.on_seq(s, t += kMs), IoSeqVerdict::kNew) << s;
  }
  EXPECT_EQ(c.newest(), 2u);
  EXPECT_EQ(c.lost(), 0u);
  // Across the wrap: 0xFFFFFFFF is behind 1, a gap across the wrap counts as loss.
  EXPECT_EQ(c.on_seq(0xFFFFFFFFu, t += kMs), IoSeqVerdict::kLate);
  EXPECT_EQ(c.on_seq(5u, t += kMs), IoSeqVerdict::kNew);
  EXPECT_EQ(c.lost(), 2u);  // 3 and 4
  EXPECT_EQ(c.rejected(), 0u);
}

TEST(IoSequenceCheck, when_late_datagram_crosses_the_wrap_expect_late_and_its_gap_filled) {
  IoSequenceCheck c(kSilenceS);
  EXPECT_EQ(c.on_seq(0xFFFFFFFEu, 0), IoSeqVerdict::kNew);
  EXPECT_EQ(c.on_seq(0u, kMs), IoSeqVerdict::kNew);  // 0xFFFFFFFF still missing
  EXPECT_EQ(c.lost(), 1u);
  EXPECT_EQ(c.on_seq(0xFFFFFFFFu, 2 * kMs), IoSeqVerdict::kLate);
  EXPECT_EQ(c.lost(), 0u);
  EXPECT_EQ(c.late(), 1u);
  EXPECT_EQ(c.on_seq(0u, 3 * kMs), IoSeqVerdict::kLate) << "a repeat of the newest";
}

TEST(IoSequenceCheck,
     when_a_single_0xffffffff_garbage_seq_arrives_expect_it_rejected_and_stream_continues) {
  for (const std::uint32_t start : {100u, 0x90000000u}) {
    SCOPED_TRACE(start);
    IoSequenceCheck c(kSilenceS);
    std::int64_t t = 0;
    for (std::uint32_t s = start; s < start + 10; ++s)
      ASSERT_EQ(c.on_seq(s, t += kMs), IoSeqVerdict::kNew);
    // 0xFFFFFFFF is far behind 109 and far (> kMaxForwardJump) ahead of 0x90000009.
    EXPECT_EQ(c.on_seq(0xFFFFFFFFu, t += kMs), IoSeqVerdict::kRejected);
    for (std::uint32_t s = start + 10; s < start + 20; ++s) {
      EXPECT_EQ(c.on_seq(s, t += kMs), IoSeqVerdict::kNew)
          << "the stream is not locked out at " << s;
    }
    EXPECT_EQ(c.newest(), start + 19);
    EXPECT_EQ(c.rejected(), 1u);
    EXPECT_EQ(c.lost(), 0u);
  }
}

TEST(IoSequenceCheck, when_controller_reboots_after_the_silence_expect_new_epoch_accepted) {
  IoSequenceCheck c(kSilenceS);
  std::int64_t t = 0;
  for (std::uint32_t s = 1; s <= 5000; ++s) c.on_seq(s, t += kMs);
  // Reboot: quiet for longer than the silence, then counting from 1 again.
  t += 600 * kMs;
  EXPECT_EQ(c.on_seq(1u, t), IoSeqVerdict::kNewEpoch);
  EXPECT_EQ(c.on_seq(2u, t += kMs), IoSeqVerdict::kNew);
  EXPECT_EQ(c.on_seq(3u, t += kMs), IoSeqVerdict::kNew);
  EXPECT_EQ(c.newest(), 3u);
  EXPECT_EQ(c.epochs(), 1u);
  EXPECT_EQ(c.rejected(), 0u);
  EXPECT_EQ(c.lost(), 0u) << "the old stream's end is not loss";
  // A stray far from the new epoch is rejected as before.
  EXPECT_EQ(c.on_seq(0x80000000u, t += kMs), IoSeqVerdict::kRejected);
  EXPECT_EQ(c.on_seq(4u, t += kMs), IoSeqVerdict::kNew);
}

TEST(IoSequenceCheck,
     when_controller_reboots_without_the_silence_expect_rejected_counted_until_the_silence_passed) {
  IoSequenceCheck c(kSilenceS);
  std::int64_t t = 0;
  for (std::uint32_t s = 1; s <= 5000; ++s) c.on_seq(s, t += kMs);
  const std::int64_t last_used = t;
  // Back after 100 ms (< 0.5 s): the restarted stream is refused...
  t += 100 * kMs;
  std::uint32_t s = 1;
  for (; t - last_used <= 500 * kMs; ++s, t += kMs) {
    ASSERT_EQ(c.on_seq(s, t), IoSeqVerdict::kRejected)
        << "seq " << s << " at " << (t - last_used) / kMs << " ms";
  }
  EXPECT_EQ(c.rejected(), 401u);  // 100 ms .. 500 ms after the last used one, one per ms
  EXPECT_EQ(c.epochs(), 0u);
  // ...until nothing has been used for the silence: then it is the new epoch.
  EXPECT_EQ(c.on_seq(s, t), IoSeqVerdict::kNewEpoch);
  EXPECT_EQ(c.on_seq(s + 1, t + kMs), IoSeqVerdict::kNew);
  EXPECT_EQ(c.epochs(), 1u);
}

TEST(IoSequenceCheck, when_silence_is_not_positive_expect_refused) {
  EXPECT_THROW(IoSequenceCheck(0.0), std::invalid_argument);
  EXPECT_THROW(IoSequenceCheck(-1.0), std::invalid_argument);
}

TEST(IoControllerConfig, stream_epoch_silence_s_is_read_and_validated_against_the_sample_age) {
  const std::string src = SATYRR_SOURCE_DIR "/deploy/config/";
  auto devices_with = [&](const std::string& line) {
    std::FILE* in = std::fopen((src + "hmi_devices.yaml").c_str(), "r");
    std::string s;
    char buf[4096];
    std::size_t n = 0;
    while (in && (n = std::fread(buf, 1, sizeof buf, in)) > 0) s.append(buf, n);
    if (in) std::fclose(in);
    // The deployed file's own stream_epoch_silence_s line, replaced (or removed).
    const auto at = s.find("    stream_epoch_silence_s:");
    s.replace(at, s.find('\n', at) + 1 - at, line);
    const std::string path = ::testing::TempDir() + "/devices_epoch.yaml";
    std::FILE* out = std::fopen(path.c_str(), "w");
    std::fwrite(s.data(), 1, s.size(), out);
    std::fclose(out);
    return path;
  };
  const std::string pilot = src + "pilots/pilot_b.yaml";
  EXPECT_DOUBLE_EQ(
      satyrr::hmi_io::load_hmi_setup(devices_with(""), pilot).iocontroller.stream_epoch_silence_s,
      0.5)
      << "the default";
  EXPECT_DOUBLE_EQ(
      satyrr::hmi_io::load_hmi_setup(devices_with("    stream_epoch_silence_s: 2.0\n"), pilot)
          .iocontroller.stream_epoch_silence_s,
      2.0);
  for (const char* bad : {"    stream_epoch_silence_s: 0\n", "    stream_epoch_silence_s: 0.015\n",
                          "    stream_epoch_silence_s: 100\n", "    stream_epoch_silence_s:\n"}) {
    SCOPED_TRACE(bad);
    try {
      satyrr::hmi_io::load_hmi_setup(devices_with(bad), pilot);
      ADD_FAILURE() << "accepted";
    } catch (const satyrr::config::ConfigError& e) {
      EXPECT_EQ(e.key(), "backends.iocontroller.stream_epoch_silence_s") << e.what();
    }
  }
}

TEST(
    IoSequenceCheck,
    when_a_short_lived_controller_reboots_just_behind_its_old_newest_expect_new_epoch_after_silence) {
  IoSequenceCheck c(kSilenceS);
  EXPECT_EQ(c.on_seq(1u, 0), IoSeqVerdict::kNew);
  EXPECT_EQ(c.on_seq(2u, kMs), IoSeqVerdict::kNew);
  EXPECT_EQ(c.on_seq(3u, 2 * kMs), IoSeqVerdict::kNew);
  // Within the silence, 1 is just a late repeat...
  EXPECT_EQ(c.on_seq(1u, 3 * kMs), IoSeqVerdict::kLate);
  // ...after it, the controller counting from 1 again is a new epoch, not "late".
  EXPECT_EQ(c.on_seq(1u, 600 * kMs), IoSeqVerdict::kNewEpoch);
  EXPECT_EQ(c.on_seq(2u, 601 * kMs), IoSeqVerdict::kNew);
  EXPECT_EQ(c.epochs(), 1u);
}
