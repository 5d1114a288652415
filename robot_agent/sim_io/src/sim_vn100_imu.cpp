#include "satyrr/robot_sim_io/sim_vn100_imu.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>

#include "satyrr/robot_io/vn100_imu_sample.hpp"

namespace satyrr::robot_sim_io {

using robot_io::Vn100Packet;

Vn100Packet vn100_packet_for(const robot::ImuSample& s, const robot_io::ImuConfig& m) {
  constexpr double kToDeg = 180.0 / std::numbers::pi;
  Vn100Packet p;
  p.fields =
      robot_io::kVn100TimeStartup | robot_io::kVn100YawPitchRoll | robot_io::kVn100AngularRate;
  p.time_startup_ns = static_cast<std::uint64_t>(std::max<std::int64_t>(s.sample_stamp_mono_ns, 0));
  p.yaw_pitch_roll_deg = {0.0F, static_cast<float>(m.pitch_sign * s.pitch_rad * kToDeg),
                          static_cast<float>(s.roll_rad * kToDeg)};
  p.angular_rate_radps = {0.0F, 0.0F, static_cast<float>(s.yaw_rate_radps)};
  p.angular_rate_radps[static_cast<std::size_t>(m.pitch_rate_axis)] =
      static_cast<float>(m.pitch_rate_sign * s.pitch_rate_radps);
  return p;
}

SimVn100Imu::SimVn100Imu(robot::Imu& source, const robot_io::ImuConfig& mounting,
                         const SimImuStreamConfig& stream, std::uint64_t seed)
    : source_(source),
      mounting_(mounting),
      stream_(stream),
      rng_(seed ^ 0x5EED1A0ULL),
      check_(mounting),
      clock_(mounting.time_offset_window_s) {
  if (stream_.garbage_max_bytes < 1 || stream_.garbage_max_bytes > 64 || stream_.max_chunks < 1) {
    throw std::invalid_argument(
        "simulated VN-100: garbage_max_bytes must be 1..64 and max_chunks >= 1");
  }
}

int SimVn100Imu::uniform_int(int lo, int hi) noexcept {
  const double u = uniform_(rng_);
  return std::min(hi, lo + static_cast<int>(u * static_cast<double>(hi - lo + 1)));
}

std::size_t SimVn100Imu::build_stream(const robot::ImuSample& s) noexcept {
  std::size_t n = 0;
  if (stream_.garbage_probability > 0.0 && uniform_(rng_) < stream_.garbage_probability) {
    const int g = uniform_int(1, stream_.garbage_max_bytes);
    for (int k = 0; k < g; ++k) bytes_[n++] = static_cast<std::uint8_t>(uniform_int(0, 255));
    stats_.garbage_bytes += static_cast<std::uint64_t>(g);
  }
  const std::size_t packet_at = n;
  const std::size_t len = robot_io::encode_vn100_packet(vn100_packet_for(s, mounting_),
                                                        bytes_.data() + n, bytes_.size() - n);
  if (len == 0) return 0;
  ++stats_.packets_encoded;
  n += len;
  if (stream_.corrupt_probability > 0.0 && uniform_(rng_) < stream_.corrupt_probability) {
    // After sync, group and mask: a single bit error the CRC must catch.
    const auto at = packet_at + static_cast<std::size_t>(uniform_int(4, static_cast<int>(len) - 1));
    bytes_[at] = static_cast<std::uint8_t>(bytes_[at] ^ (1U << uniform_int(0, 7)));
    ++stats_.packets_corrupted;
  }
  return n;
}

robot::DeviceStatus SimVn100Imu::poll(std::int64_t now_mono_ns, robot::ImuSample& latest) noexcept {
  source_.poll(now_mono_ns, source_sample_);
  if (source_sample_.valid && source_sample_.sample_count != last_source_count_) {
    last_source_count_ = source_sample_.sample_count;
    const std::size_t n = build_stream(source_sample_);
    const int chunks = std::min(uniform_int(1, stream_.max_chunks), static_cast<int>(n));
    auto on_packet = [&](const Vn100Packet& p) {
      if (robot_io::accept_vn100_packet(p, mounting_, now_mono_ns, check_, clock_, latest))
        ++stats_.samples_delivered;
    };
    std::size_t at = 0;
    for (int c = 0; c < chunks && at < n; ++c) {
      // The last chunk takes the rest; the others a random share of what is left.
      const std::size_t left = n - at;
      const int chunks_left = chunks - c;
      const std::size_t take = chunks_left == 1
                                   ? left
                                   : static_cast<std::size_t>(uniform_int(
                                         1, static_cast<int>(left) - (chunks_left - 1)));
      parser_.feed(bytes_.data() + at, take, on_packet);
      at += take;
      ++stats_.chunks;
    }
  }
  return robot_io::imu_status(latest, now_mono_ns, mounting_);
}

}  // namespace satyrr::robot_sim_io
