#pragma once
// Helpers for the plant tests: run a plant, find zero crossings.

#include <functional>
#include <vector>

#include "tecs/core/constants.hpp"
#include "tecs/plant/plant.hpp"
#include "test_scenarios.hpp"

namespace tecs::testing {

//! Runs the plant to its end, calling each(plant) after every tick.
inline void run_plant(plant::Plant& p, const std::function<void(const plant::Plant&)>& each) {
  while (p.tick() < p.timing().ticks) {
    p.step();
    each(p);
  }
}

//! Times at which a sampled signal crosses zero upward, linearly interpolated.
class UpwardZeroCrossings {
 public:
  void add(double t_s, double value) {
    if (have_ && previous_ < 0.0 && value >= 0.0) {
      times_.push_back(previous_t_ + (t_s - previous_t_) * (-previous_) / (value - previous_));
    }
    previous_t_ = t_s;
    previous_ = value;
    have_ = true;
  }
  const std::vector<double>& times() const { return times_; }
  //! Mean frequency over the recorded whole periods [rad/s].
  double angular_frequency() const {
    const double periods = static_cast<double>(times_.size() - 1);
    return 2.0 * core::kPi * periods / (times_.back() - times_.front());
  }

 private:
  bool have_ = false;
  double previous_t_ = 0.0;
  double previous_ = 0.0;
  std::vector<double> times_;
};

}  // namespace tecs::testing
