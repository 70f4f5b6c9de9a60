#pragma once
// The distribution of the rate group's period errors [ns] in fixed memory, however long the
// run: a day at 1 kHz is 86.4 million ticks, 0.7 GB kept one by one. Values are counted in
// buckets, one per value below 128 ns (exact) and, above, 64 buckets per power of two, so a
// bucket is at most 1/64 of the values in it wide and its midpoint, which quantile() returns,
// is within 1/128 (0.8 %) of any of them. Negative values (a tick begun before its deadline)
// have buckets of their own, mirrored. Count, minimum and maximum are exact. Two tables of 3,776
// counts: 60 kB. Real-time safety: add() and every accessor are real-time safe (fixed
// memory, no lock); quantile() throws only on bad arguments.

#include <array>
#include <bit>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace tecs::exec {

class PeriodErrorHistogram {
 public:
  //! Counts one value [ns].
  void add(std::int64_t value_ns) {
    if (value_ns < 0)
      ++negative_[bucket_of(magnitude(value_ns))];
    else
      ++positive_[bucket_of(static_cast<std::uint64_t>(value_ns))];
    if (count_ == 0 || value_ns < min_) min_ = value_ns;
    if (count_ == 0 || value_ns > max_) max_ = value_ns;
    ++count_;
  }

  std::uint64_t count() const { return count_; }
  std::int64_t min() const { return min_; }
  std::int64_t max() const { return max_; }

  //! The value of rank floor(q * count) (0-based, at most count - 1) in sorted order, as the
  //! midpoint of its bucket (exact below 128 ns in magnitude, else within 1/128 of it), kept
  //! within [min, max]; the first and the last rank are min and max, exact. q in [0, 1]; count
  //! must not be 0.
  std::int64_t quantile(double q) const {
    if (count_ == 0) throw std::logic_error("PeriodErrorHistogram::quantile of no values");
    if (!(q >= 0.0 && q <= 1.0)) throw std::invalid_argument("PeriodErrorHistogram::quantile: q outside [0, 1]");
    std::uint64_t rank = static_cast<std::uint64_t>(q * static_cast<double>(count_));
    if (rank >= count_) rank = count_ - 1;
    if (rank == 0) return min_;  // the ends are known exactly
    if (rank == count_ - 1) return max_;
    std::uint64_t seen = 0;
    for (std::size_t i = kBuckets; i-- > 0;) {  // negatives, most negative first
      seen += negative_[i];
      if (seen > rank) return within_range(negated(midpoint(i)));
    }
    for (std::size_t i = 0; i < kBuckets; ++i) {
      seen += positive_[i];
      if (seen > rank) return within_range(static_cast<std::int64_t>(midpoint(i)));
    }
    return max_;  // not reached: the counts add up to count_
  }

  //! The bucket of a magnitude and the range of magnitudes it holds, [lower, lower + width).
  static std::size_t bucket_of(std::uint64_t v) {
    if (v < kExact) return static_cast<std::size_t>(v);
    const int msb = 63 - std::countl_zero(v);  // >= kExactBits
    const int shift = msb - kSubBits;
    return kExact + static_cast<std::size_t>(msb - kExactBits) * kSub + static_cast<std::size_t>((v >> shift) - kSub);
  }
  static std::uint64_t lower_of(std::size_t bucket) {
    if (bucket < kExact) return bucket;
    const std::size_t octave = (bucket - kExact) / kSub, sub = (bucket - kExact) % kSub;
    return static_cast<std::uint64_t>(kSub + sub) << (octave + 1);
  }
  static std::uint64_t width_of(std::size_t bucket) { return bucket < kExact ? 1 : std::uint64_t{1} << ((bucket - kExact) / kSub + 1); }
  static constexpr std::size_t kBuckets = 128 + 57 * 64;  // magnitudes up to 2^64 - 1

 private:
  static constexpr int kExactBits = 7, kSubBits = 6;
  static constexpr std::uint64_t kExact = 1u << kExactBits, kSub = 1u << kSubBits;

  static std::uint64_t magnitude(std::int64_t v) {  // |v|, also for the most negative value
    return static_cast<std::uint64_t>(-(v + 1)) + 1;
  }
  static std::int64_t negated(std::uint64_t m) {  // -m, the most negative value for m >= 2^63
    return m >= (std::uint64_t{1} << 63) ? std::numeric_limits<std::int64_t>::min() : -static_cast<std::int64_t>(m);
  }
  static std::uint64_t midpoint(std::size_t bucket) { return lower_of(bucket) + (width_of(bucket) - 1) / 2; }
  std::int64_t within_range(std::int64_t v) const { return v < min_ ? min_ : (v > max_ ? max_ : v); }

  std::array<std::uint64_t, kBuckets> positive_{};
  std::array<std::uint64_t, kBuckets> negative_{};
  std::uint64_t count_ = 0;
  std::int64_t min_ = 0, max_ = 0;
};

}  // namespace tecs::exec
