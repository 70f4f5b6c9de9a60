#include "tecs/plant/actuator_set.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tecs::plant {

ActuatorSet::ActuatorSet(const core::Scenario& sc, std::vector<double> deployed_lengths_m)
    : deployed_m_(std::move(deployed_lengths_m)), reels_(sc.segments.size()) {
  if (deployed_m_.size() != sc.segments.size()) throw std::invalid_argument("ActuatorSet: one length per segment");
  for (std::size_t j = 0; j < sc.segments.size(); ++j) {
    if (sc.segments[j].reel) reels_[j].emplace(sc.segments[j].reel->limits);
  }
  if (const auto c = sc.crawler_index()) {
    if (*c == 0 || *c + 1 >= sc.bodies.size()) {
      throw std::invalid_argument("ActuatorSet: the crawler body " + sc.bodies[*c].name + " must be an inner body");
    }
    crawler_body_ = *c;
    crawler_.emplace(*sc.bodies[*c].crawler);
  }
}

ActuatorCommands ActuatorSet::zero_commands() const {
  ActuatorCommands c;
  c.reel_rate_m_per_s.assign(deployed_m_.size(), 0.0);
  return c;
}

void ActuatorSet::begin_tick(const ActuatorCommands& commands, double t0_s, double period_s, std::int64_t tick) {
  auto fail = [tick](const std::string& what) {
    std::ostringstream os;
    os << "tick " << tick << ": " << what;
    throw std::invalid_argument(os.str());
  };
  if (commands.reel_rate_m_per_s.size() != deployed_m_.size()) {
    fail("reel command has " + std::to_string(commands.reel_rate_m_per_s.size()) + " rates for " + std::to_string(deployed_m_.size()) +
         " segments");
  }
  for (std::size_t j = 0; j < deployed_m_.size(); ++j) {
    const double rate = commands.reel_rate_m_per_s[j];
    if (!std::isfinite(rate)) fail("reel rate of segment " + std::to_string(j) + " is not finite");
    if (reels_[j])
      reels_[j]->begin_tick(rate, period_s);
    else if (rate != 0.0)
      fail("segment " + std::to_string(j) + " has no reel but was commanded " + std::to_string(rate) + " m/s");
  }
  if (!std::isfinite(commands.crawler_rate_m_per_s)) fail("crawler rate is not finite");
  if (crawler_)
    crawler_->begin_tick(commands.crawler_rate_m_per_s, period_s);
  else if (commands.crawler_rate_m_per_s != 0.0)
    fail("there is no crawler but it was commanded to move");
  tick_start_s_ = t0_s;
  period_s_ = period_s;

  // End of travel: the extremes of each segment's l_0 over the tick.
  for (std::size_t j = 0; j < deployed_m_.size(); ++j) {
    double lowest = deployed_m_[j] + (reels_[j] ? reels_[j]->min_displacement() : 0.0);
    if (crawler_body_ && j + 1 == *crawler_body_) lowest += crawler_->min_displacement();
    if (crawler_body_ && j == *crawler_body_) lowest -= crawler_->max_displacement();
    if (lowest < kMinimumNaturalLength_m) {
      std::ostringstream os;
      os << "segment " << j << " would reach a natural length of " << lowest << " m (end of travel is " << kMinimumNaturalLength_m << " m)";
      fail(os.str());
    }
  }
}

void ActuatorSet::lengths_at(double t_s, std::span<double> lengths_m, std::span<double> rates_m_per_s) const {
  const double tau = t_s - tick_start_s_;
  for (std::size_t j = 0; j < deployed_m_.size(); ++j) {
    lengths_m[j] = deployed_m_[j];
    rates_m_per_s[j] = 0.0;
    if (reels_[j]) {
      lengths_m[j] += reels_[j]->displacement_at(tau);
      rates_m_per_s[j] += reels_[j]->rate_at(tau);
    }
  }
  if (crawler_body_) {
    const double s = crawler_->displacement_at(tau);
    const double u = crawler_->rate_at(tau);
    lengths_m[*crawler_body_ - 1] += s;
    rates_m_per_s[*crawler_body_ - 1] += u;
    lengths_m[*crawler_body_] -= s;
    rates_m_per_s[*crawler_body_] -= u;
  }
}

void ActuatorSet::end_tick() {
  std::vector<double> rates(deployed_m_.size());
  std::vector<double> lengths(deployed_m_.size());
  lengths_at(tick_start_s_ + period_s_, lengths, rates);
  deployed_m_ = lengths;
  tick_start_s_ += period_s_;  // displacements now count from the new tick's start
  for (auto& r : reels_) {
    if (r) r->end_tick();
  }
  if (crawler_) {
    crawler_travel_m_ += crawler_->displacement_at(period_s_);
    crawler_->end_tick();
  }
}

bool ActuatorSet::at_rest_under(const ActuatorCommands& commands) const {
  for (std::size_t j = 0; j < reels_.size(); ++j) {
    if (reels_[j] && reels_[j]->rate_m_per_s() != 0.0) return false;
    if (j < commands.reel_rate_m_per_s.size() && commands.reel_rate_m_per_s[j] != 0.0) return false;
  }
  if (crawler_ && crawler_->rate_m_per_s() != 0.0) return false;
  return commands.crawler_rate_m_per_s == 0.0;
}

}  // namespace tecs::plant
