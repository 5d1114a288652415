#include "satyrr/common/histogram.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace satyrr {

int Histogram::bucket_of(std::uint64_t v) {
  if (v < static_cast<std::uint64_t>(kSubBuckets)) return static_cast<int>(v);
  const int exp = 63 - std::countl_zero(v);  // >= kSubBits
  const int shift = exp - kSubBits;
  const int sub = static_cast<int>((v >> shift) & (kSubBuckets - 1));
  const int b = (exp - kSubBits + 1) * kSubBuckets + sub;
  return std::min(b, kBuckets - 1);
}

std::uint64_t Histogram::upper_edge(int bucket) {
  if (bucket < kSubBuckets) return static_cast<std::uint64_t>(bucket);
  const int group = bucket / kSubBuckets;  // >= 1
  const int sub = bucket % kSubBuckets;
  const int exp = group + kSubBits - 1;
  const int shift = exp - kSubBits;
  const std::uint64_t base =
      (static_cast<std::uint64_t>(kSubBuckets) + static_cast<std::uint64_t>(sub)) << shift;
  return base + ((std::uint64_t{1} << shift) - 1);
}

void Histogram::record(std::int64_t value) {
  const std::int64_t v = std::max<std::int64_t>(value, 0);
  ++buckets_[static_cast<std::size_t>(bucket_of(static_cast<std::uint64_t>(v)))];
  if (count_ == 0 || v < min_) min_ = v;
  if (v > max_) max_ = v;
  sum_ += v;
  ++count_;
}

void Histogram::reset() { *this = Histogram{}; }

void Histogram::merge(const Histogram& other) {
  if (other.count_ == 0) return;
  for (std::size_t i = 0; i < buckets_.size(); ++i) buckets_[i] += other.buckets_[i];
  if (count_ == 0 || other.min_ < min_) min_ = other.min_;
  max_ = std::max(max_, other.max_);
  sum_ += other.sum_;
  count_ += other.count_;
}

std::int64_t Histogram::quantile(double q) const {
  if (count_ == 0) return 0;
  q = std::clamp(q, 0.0, 1.0);
  const auto rank = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(count_)));
  const std::uint64_t target = std::max<std::uint64_t>(rank, 1);
  std::uint64_t seen = 0;
  for (int b = 0; b < kBuckets; ++b) {
    seen += buckets_[static_cast<std::size_t>(b)];
    if (seen >= target) {
      return std::min<std::int64_t>(static_cast<std::int64_t>(upper_edge(b)), max_);
    }
  }
  return max_;
}

}  // namespace satyrr
