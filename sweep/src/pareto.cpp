#include "tecs/sweep/pareto.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace tecs::sweep {

std::vector<std::size_t> pareto_front(const std::vector<FigurePair>& p) {
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return p[a].x != p[b].x ? p[a].x < p[b].x : p[a].y < p[b].y; });
  // In increasing x (then y), a point is on the front when its y is below every y before it,
  // or when it equals the last point kept.
  std::vector<std::size_t> front;
  double lowest_y = std::numeric_limits<double>::infinity();
  for (std::size_t i : order) {
    const bool equal_to_last = !front.empty() && p[front.back()].x == p[i].x && p[front.back()].y == p[i].y;
    if (p[i].y < lowest_y || equal_to_last) {
      front.push_back(i);
      lowest_y = std::min(lowest_y, p[i].y);
    }
  }
  return front;
}

}  // namespace tecs::sweep
