#pragma once
// Ticks counted in each whole second of wall time (CLOCK_MONOTONIC) since the run started:
// what a run's average hides. On a shared host the vCPUs slow down for seconds at a time, so
// a lockstep run's ticks per second swings (docs/dds.md, speed); the median second is the
// stack's own pace, the slowest seconds are the host's stalls. A second in which no tick
// ended counts as 0 ticks. One comparison per tick. What is kept is how many seconds held
// each count, not the count of each second: memory grows with the number of distinct counts
// (a real-time run at a steady rate has two or three), not with the run's length, so a soak of
// days holds what a minute does. The summary is exact all the same. Real-time safety:
// tick_ended() allocates only when a second ends with a count not seen before (a map node; two
// or three in a steady run); summary() is not real-time safe.

#include <cstdint>
#include <iterator>
#include <map>

namespace tecs::exec {

class WallSecondTicks {
 public:
  //! Statistics over the whole seconds counted so far (all 0 when none is complete).
  struct Summary {
    std::size_t seconds = 0;
    std::int64_t min = 0, median = 0, max = 0;  // ticks in one second
  };

  //! start_ns: the run's start [CLOCK_MONOTONIC ns]; the first second is [start, start + 1 s).
  explicit WallSecondTicks(std::int64_t start_ns) : second_end_ns_(start_ns + kSecondNs) {}

  //! A tick ended at end_ns [CLOCK_MONOTONIC ns], not before the one before it.
  void tick_ended(std::int64_t end_ns) {
    if (end_ns >= second_end_ns_) {
      ++seconds_with_[current_];
      ++seconds_;
      current_ = 0;
      second_end_ns_ += kSecondNs;
      if (end_ns >= second_end_ns_) {  // whole seconds with no tick at all
        const std::int64_t empty = (end_ns - second_end_ns_) / kSecondNs + 1;
        seconds_with_[0] += empty;
        seconds_ += static_cast<std::size_t>(empty);
        second_end_ns_ += empty * kSecondNs;
      }
    }
    ++current_;
  }

  //! Over the complete seconds only (the second in progress is left out).
  Summary summary() const {
    Summary s;
    if (seconds_ == 0) return s;
    s.seconds = seconds_;
    s.min = seconds_with_.begin()->first;
    s.max = seconds_with_.rbegin()->first;
    const std::size_t n = seconds_;
    s.median = n % 2 ? count_at_rank(n / 2) : (count_at_rank(n / 2 - 1) + count_at_rank(n / 2)) / 2;
    return s;
  }

  //! How many different per-second counts are held: what the memory grows with.
  std::size_t distinct_counts() const { return seconds_with_.size(); }

 private:
  //! The count of the second at `rank` (0-based) of all complete seconds sorted by count.
  std::int64_t count_at_rank(std::size_t rank) const {
    std::size_t below = 0;
    for (const auto& [count, seconds] : seconds_with_) {
      below += static_cast<std::size_t>(seconds);
      if (rank < below) return count;
    }
    return std::prev(seconds_with_.end())->first;  // not reached: rank < seconds_
  }

  static constexpr std::int64_t kSecondNs = 1'000'000'000;
  std::int64_t second_end_ns_;
  std::int64_t current_ = 0;
  std::size_t seconds_ = 0;                            // complete seconds so far
  std::map<std::int64_t, std::int64_t> seconds_with_;  // ticks in a second -> seconds with that many
};

}  // namespace tecs::exec
