#pragma once
// Ticks counted in each whole second of wall time (CLOCK_MONOTONIC) since the run started:
// what a run's average hides. On a shared host the vCPUs slow down for seconds at a time, so
// a lockstep run's ticks per second swings (docs/dds.md, speed); the median second is the
// stack's own pace, the slowest seconds are the host's stalls. A second in which no tick
// ended counts as 0 ticks. One comparison per tick; the counts are kept, 8 bytes per second of
// wall time (0.7 MB for a day of real time).

#include <algorithm>
#include <cstdint>
#include <vector>

namespace tecs::nodes {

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
    while (end_ns >= second_end_ns_) {
      counts_.push_back(current_);
      current_ = 0;
      second_end_ns_ += kSecondNs;
    }
    ++current_;
  }

  //! Over the complete seconds only (the second in progress is left out).
  Summary summary() const {
    Summary s;
    if (counts_.empty()) return s;
    std::vector<std::int64_t> c = counts_;
    std::sort(c.begin(), c.end());
    s.seconds = c.size();
    s.min = c.front();
    s.max = c.back();
    s.median = c.size() % 2 ? c[c.size() / 2] : (c[c.size() / 2 - 1] + c[c.size() / 2]) / 2;
    return s;
  }

 private:
  static constexpr std::int64_t kSecondNs = 1'000'000'000;
  std::int64_t second_end_ns_;
  std::int64_t current_ = 0;
  std::vector<std::int64_t> counts_;
};

}  // namespace tecs::nodes
