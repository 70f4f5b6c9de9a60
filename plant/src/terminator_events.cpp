#include "tecs/plant/terminator_events.hpp"

#include <algorithm>

namespace tecs::plant {

namespace {
//! Time at which a margin going from m0 (at t0) to m1 (at t1) is zero, linearly.
double zero_time(double t0, double m0, double t1, double m1) { return t0 + (t1 - t0) * m0 / (m0 - m1); }

//! The zero of margin(t) between t0 and t1 (where it has the signs of m0 and m1), by the
//! Illinois variant of regula falsi, to 1e-6 s or 60 evaluations.
double located_zero(double t0, double m0, double t1, double m1, const std::function<double(double)>& margin) {
  int side = 0;
  double t = zero_time(t0, m0, t1, m1);
  for (int i = 0; i < 60 && t1 - t0 > 1e-6; ++i) {
    t = zero_time(t0, m0, t1, m1);
    const double m = margin(t);
    if ((m < 0.0) == (m0 < 0.0)) {
      t0 = t, m0 = m;
      if (side == -1) m1 *= 0.5;
      side = -1;
    } else {
      t1 = t, m1 = m;
      if (side == 1) m0 *= 0.5;
      side = 1;
    }
  }
  return t;
}
}  // namespace

std::string_view to_string(TerminatorCrossing c) {
  switch (c) {
    case TerminatorCrossing::enter_penumbra:
      return "enter_penumbra";
    case TerminatorCrossing::enter_umbra:
      return "enter_umbra";
    case TerminatorCrossing::leave_umbra:
      return "leave_umbra";
    case TerminatorCrossing::leave_penumbra:
      return "leave_penumbra";
  }
  return "unknown";
}

void TerminatorWatch::start(double t_s, const ShadowMargins& margins) {
  started_ = true;
  sunward_ = false;
  t_s_ = t_s;
  margins_ = margins;
}

void TerminatorWatch::advance_sunward(double t_s) {
  // Lit on both sides of the interval is what a sunward sample means; a previous sample in
  // shadow would need a crossing in between, which advance() places (at this sample's time,
  // as the margins here are not known).
  if (started_ && !sunward_ && (margins_.penumbra < 0.0 || margins_.umbra < 0.0)) advance(t_s, ShadowMargins{0.0, 0.0});
  started_ = true;
  sunward_ = true;
  t_s_ = t_s;
}

void TerminatorWatch::advance(double t_s, const ShadowMargins& m) { advance(t_s, m, nullptr); }

void TerminatorWatch::advance(double t_s, const ShadowMargins& m, const std::function<ShadowMargins(double)>& margins_at) {
  if (!started_) {
    start(t_s, m);
    return;
  }
  if (sunward_) {  // lit, margins unknown: a crossing from there is placed at that sample
    margins_ = ShadowMargins{0.0, 0.0};
    sunward_ = false;
  }
  const ShadowMargins& p = margins_;
  auto crossing = [&](double ShadowMargins::*which) {
    const double m0 = p.*which, m1 = m.*which;
    if (!margins_at) return zero_time(t_s_, m0, t_s, m1);
    return located_zero(t_s_, m0, t_s, m1, [&](double t) { return margins_at(t).*which; });
  };
  std::vector<TerminatorEvent> found;
  if (model_ == ShadowModel::conical) {
    if (p.penumbra >= 0.0 && m.penumbra < 0.0) {
      found.push_back({crossing(&ShadowMargins::penumbra), TerminatorCrossing::enter_penumbra});
    } else if (p.penumbra < 0.0 && m.penumbra >= 0.0) {
      found.push_back({crossing(&ShadowMargins::penumbra), TerminatorCrossing::leave_penumbra});
    }
  }
  if (p.umbra >= 0.0 && m.umbra < 0.0) {
    found.push_back({crossing(&ShadowMargins::umbra), TerminatorCrossing::enter_umbra});
  } else if (p.umbra < 0.0 && m.umbra >= 0.0) {
    found.push_back({crossing(&ShadowMargins::umbra), TerminatorCrossing::leave_umbra});
  }
  std::sort(found.begin(), found.end(), [](const TerminatorEvent& a, const TerminatorEvent& b) { return a.time_s < b.time_s; });
  events_.insert(events_.end(), found.begin(), found.end());
  t_s_ = t_s;
  margins_ = m;
}

}  // namespace tecs::plant
