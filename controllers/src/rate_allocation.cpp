#include "tecs/controllers/rate_allocation.hpp"

#include <algorithm>

namespace tecs::controllers {

bool segment_is_actuated(std::size_t j, const ChainParameters& chain) {
  if (chain.has_reel[j]) return true;
  return chain.crawler_body && (j + 1 == *chain.crawler_body || j == *chain.crawler_body);
}

void size_rates(ActuatorRates& rates, const ChainParameters& chain) {
  rates.reel_rate_m_per_s.assign(chain.segment_count(), 0.0);
  rates.unreachable_m_per_s.assign(chain.segment_count(), 0.0);
  rates.crawler_rate_m_per_s = 0.0;
}

void allocate_rates(std::span<const double> d, const ChainParameters& chain, ActuatorRates& out) {
  const std::size_t s = chain.segment_count();
  std::fill(out.reel_rate_m_per_s.begin(), out.reel_rate_m_per_s.end(), 0.0);
  std::fill(out.unreachable_m_per_s.begin(), out.unreachable_m_per_s.end(), 0.0);
  out.crawler_rate_m_per_s = 0.0;
  // What the crawler gives each segment: + below the elevator, - above it.
  auto from_crawler = [&](std::size_t j) {
    if (!chain.crawler_body) return 0.0;
    if (j + 1 == *chain.crawler_body) return out.crawler_rate_m_per_s;
    if (j == *chain.crawler_body) return -out.crawler_rate_m_per_s;
    return 0.0;
  };
  if (chain.crawler_body) {
    const std::size_t below = *chain.crawler_body - 1, above = *chain.crawler_body;
    if (!chain.has_reel[below])
      out.crawler_rate_m_per_s = d[below];
    else if (!chain.has_reel[above])
      out.crawler_rate_m_per_s = -d[above];
  }
  for (std::size_t j = 0; j < s; ++j) {
    const double rest = d[j] - from_crawler(j);
    if (chain.has_reel[j])
      out.reel_rate_m_per_s[j] = rest;
    else
      out.unreachable_m_per_s[j] = rest;
  }
}

ActuatorRates allocate_rates(std::span<const double> d, const ChainParameters& chain) {
  ActuatorRates out;
  size_rates(out, chain);
  allocate_rates(d, chain, out);
  return out;
}

}  // namespace tecs::controllers
