#include "tecs/conform/fault_plan.hpp"

#include <cmath>
#include <stdexcept>

namespace tecs::conform {

FaultPlan::FaultPlan(std::int64_t ticks, bool guidance) : nan_(ticks / 4), too_few_(ticks / 2) {
  if (ticks < kMinTicks) throw std::invalid_argument("--ticks " + std::to_string(ticks) + ": at least " + std::to_string(kMinTicks));
  if (guidance) {
    no_guidance_ = 3 * ticks / 4;
    stale_ = 7 * ticks / 8;
  }
}

Fault FaultPlan::at(std::int64_t tick) const {
  if (tick == nan_) return Fault::nan_measurement;
  if (tick == too_few_) return Fault::segment_too_few;
  if (tick == no_guidance_) return Fault::no_guidance;
  if (tick == stale_) return Fault::stale_guidance;
  return Fault::none;
}

std::int64_t FaultPlan::tick_of(Fault fault) const {
  switch (fault) {
    case Fault::nan_measurement:
      return nan_;
    case Fault::segment_too_few:
      return too_few_;
    case Fault::no_guidance:
      return no_guidance_;
    case Fault::stale_guidance:
      return stale_;
    case Fault::none:
      break;
  }
  return -1;
}

namespace {

std::string rates_of(const core::ActuatorCommand& c) {
  std::string s = "[";
  for (std::size_t i = 0; i < c.reel_rate_m_per_s.size(); ++i) s += (i ? ", " : "") + std::to_string(c.reel_rate_m_per_s[i]);
  return s + "], crawler " + std::to_string(c.crawler_rate_m_per_s);
}

bool same_rates(const core::ActuatorCommand& a, const core::ActuatorCommand& b) {
  return a.reel_rate_m_per_s == b.reel_rate_m_per_s && a.crawler_rate_m_per_s == b.crawler_rate_m_per_s;
}

}  // namespace

std::optional<std::string> judge(const Answer& a, std::int64_t tick, std::int64_t time_ns, std::size_t segments, Fault fault,
                                 const Answer* previous) {
  const std::string at = "tick " + std::to_string(tick) + ": ";
  if (a.command.tick != tick) return at + "stamped tick " + std::to_string(a.command.tick);
  if (a.time_ns != time_ns)
    return at + "stamped " + std::to_string(a.time_ns) + " ns, the frame's time is " + std::to_string(time_ns) + " ns";
  if (a.command.reel_rate_m_per_s.size() != segments) {
    return at + std::to_string(a.command.reel_rate_m_per_s.size()) + " reel rates for " + std::to_string(segments) + " segments";
  }
  bool finite = std::isfinite(a.command.crawler_rate_m_per_s);
  for (double r : a.command.reel_rate_m_per_s) finite = finite && std::isfinite(r);
  if (!finite) return at + "a rate that is not finite: " + rates_of(a.command);
  const bool held = a.origin == dds::CommandOrigin::held;
  if (fault == Fault::none) {
    if (held) return at + "COMMAND_HELD with inputs that were good";
    return std::nullopt;
  }
  if (!held) return at + "COMMAND_COMPUTED from a faulty input: " + rates_of(a.command);
  if (previous && !same_rates(a.command, previous->command)) {
    return at + "held, but not the last command: " + rates_of(a.command) + " after " + rates_of(previous->command);
  }
  return std::nullopt;
}

}  // namespace tecs::conform
