#pragma once
// Fixed-size log-linear histogram of non-negative integer values (e.g. nanoseconds).
// No allocation after construction: safe to record into from a listener or a loop.
// Relative bucket error is below 1/kSubBuckets (about 3 %); values up to 2^kMaxExp.
#include <array>
#include <cstdint>

namespace satyrr {

class Histogram {
 public:
  static constexpr int kSubBits = 5;  // 32 sub-buckets per power of two
  static constexpr int kSubBuckets = 1 << kSubBits;
  static constexpr int kMaxExp = 40;  // ~1100 s in ns
  static constexpr int kBuckets = (kMaxExp - kSubBits + 1) * kSubBuckets;

  void record(std::int64_t value);
  void reset();
  void merge(const Histogram& other);

  std::uint64_t count() const { return count_; }
  std::int64_t max() const { return max_; }
  std::int64_t min() const { return count_ ? min_ : 0; }
  double mean() const {
    return count_ ? static_cast<double>(sum_) / static_cast<double>(count_) : 0.0;
  }
  // Value at quantile q in [0, 1] (upper edge of the bucket holding it, capped at max()).
  std::int64_t quantile(double q) const;

 private:
  static int bucket_of(std::uint64_t v);
  static std::uint64_t upper_edge(int bucket);

  std::array<std::uint32_t, kBuckets> buckets_{};
  std::uint64_t count_ = 0;
  std::int64_t max_ = 0;
  std::int64_t min_ = 0;
  std::int64_t sum_ = 0;
};

}  // namespace satyrr
