// Allocation of segment rates to reels and crawler.
#include <gtest/gtest.h>

#include "tecs/controllers/chain_parameters.hpp"
#include "tecs/controllers/rate_allocation.hpp"
#include "test_scenarios.hpp"

namespace tecs::controllers {
namespace {

// The paper's chain: reels on the lower tether and on the upper platform's end of the upper
// tether, the crawler between upper_inner (no reel) and upper_outer. Asking upper_inner +a,
// upper_outer +b and the lower tether +c gives crawler a, upper reel b + a, lower reel c:
// the crawler's a comes out of upper_outer, which its reel makes up.
TEST(RateAllocation, CrawlerServesAsTheReelOfTheStationElevatorSegment) {
  const ChainParameters chain = chain_parameters(testing::paper_chain(10.0, 10.0, 0.1));
  const ActuatorRates r = allocate_rates(std::vector<double>{0.3, 0.2, 0.1}, chain);
  EXPECT_DOUBLE_EQ(r.crawler_rate_m_per_s, 0.2);
  EXPECT_DOUBLE_EQ(r.reel_rate_m_per_s[0], 0.3);
  EXPECT_DOUBLE_EQ(r.reel_rate_m_per_s[1], 0.0);
  EXPECT_DOUBLE_EQ(r.reel_rate_m_per_s[2], 0.1 + 0.2);
  for (double u : r.unreachable_m_per_s) EXPECT_EQ(u, 0.0);
  // Applied, the actuators give back exactly the asked segment rates.
  const double inner = r.crawler_rate_m_per_s, outer = r.reel_rate_m_per_s[2] - r.crawler_rate_m_per_s;
  EXPECT_DOUBLE_EQ(inner, 0.2);
  EXPECT_DOUBLE_EQ(outer, 0.1);
}

// A segment with neither reel nor crawler cannot be driven: what was asked of it is reported.
TEST(RateAllocation, UnactuatedSegmentIsReported) {
  core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  sc.segments[0].reel.reset();
  const ChainParameters chain = chain_parameters(sc);
  EXPECT_FALSE(segment_is_actuated(0, chain));
  const ActuatorRates r = allocate_rates(std::vector<double>{0.3, 0.0, 0.0}, chain);
  EXPECT_DOUBLE_EQ(r.unreachable_m_per_s[0], 0.3);
  EXPECT_DOUBLE_EQ(r.reel_rate_m_per_s[0], 0.0);
}

TEST(ChainParameters, TethersGroupThroughTheCrawler) {
  const ChainParameters chain = chain_parameters(testing::paper_chain(10.0, 10.0, 0.1));
  EXPECT_EQ(chain.tether_count, 2u);
  EXPECT_EQ(chain.tether_of_segment, (std::vector<std::size_t>{0, 1, 1}));
  EXPECT_EQ(chain.reference_body, 1u);  // the Station, the most massive body
  EXPECT_EQ(*chain.crawler_body, 2u);
}

}  // namespace
}  // namespace tecs::controllers
