#pragma once
// A one-line progress display for long runs on a terminal: sim time, speed as a multiple of
// real time, and time left. Silent when disabled (not a terminal, or --quiet).

#include <cstdio>

namespace tecs::engine {

class Progress {
 public:
  Progress(bool enabled, double total_sim_s) : enabled_(enabled), total_s_(total_sim_s) {}

  void update(double sim_s, double wall_s) {
    if (!enabled_ || wall_s - last_wall_s_ < 0.25) return;
    last_wall_s_ = wall_s;
    const double speed = wall_s > 0.0 ? sim_s / wall_s : 0.0;
    const double left_s = speed > 0.0 ? (total_s_ - sim_s) / speed : 0.0;
    std::fprintf(stderr, "\r  sim %10.1f / %.1f s   %8.0fx real time   %6.1f s left ", sim_s, total_s_, speed, left_s);
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_;
  double total_s_;
  double last_wall_s_ = -1.0;
};

}  // namespace tecs::engine
