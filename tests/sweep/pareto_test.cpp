// The Pareto front of (crawl time, Station peak), both minimised, against fronts worked by hand
// and against the definition (no point off the front is undominated; none on it is dominated).
#include <random>

#include <gtest/gtest.h>

#include "tecs/sweep/pareto.hpp"

namespace tecs::sweep {
namespace {

bool dominates(const FigurePair& p, const FigurePair& q) { return p.x <= q.x && p.y <= q.y && (p.x < q.x || p.y < q.y); }

TEST(Pareto, HandWorkedFronts) {
  EXPECT_TRUE(pareto_front({}).empty());
  EXPECT_EQ(pareto_front({{1, 1}}), (std::vector<std::size_t>{0}));
  // (3,1) (1,3) (2,2) are the front; (3,3) and (2,4) are dominated. Increasing x.
  EXPECT_EQ(pareto_front({{3, 1}, {3, 3}, {1, 3}, {2, 2}, {2, 4}}), (std::vector<std::size_t>{2, 3, 0}));
  // One point beats everything.
  EXPECT_EQ(pareto_front({{5, 5}, {1, 1}, {2, 3}}), (std::vector<std::size_t>{1}));
  // Equal points are kept together; a tie in x keeps only the lower y.
  EXPECT_EQ(pareto_front({{1, 2}, {1, 2}, {1, 3}, {0.5, 4}}), (std::vector<std::size_t>{3, 0, 1}));
}

TEST(Pareto, AgreesWithTheDefinitionOnRandomPoints) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<FigurePair> p(40);
    for (auto& q : p) q = {std::round(10 * u(rng)), std::round(10 * u(rng))};  // ties on purpose
    const auto front = pareto_front(p);
    std::vector<bool> on(p.size(), false);
    for (std::size_t i : front) on[i] = true;
    for (std::size_t i = 0; i < p.size(); ++i) {
      bool dominated = false;
      for (std::size_t j = 0; j < p.size(); ++j) dominated = dominated || dominates(p[j], p[i]);
      EXPECT_EQ(on[i], !dominated) << "trial " << trial << " point " << i;
    }
    for (std::size_t k = 1; k < front.size(); ++k) EXPECT_LE(p[front[k - 1]].x, p[front[k]].x);
  }
}

}  // namespace
}  // namespace tecs::sweep
