#pragma once
// The Pareto front of two figures both to be made small (the crawl time and the Station's peak
// acceleration): the points no other point beats in one figure without losing in the other.

#include <cstddef>
#include <vector>

namespace tecs::sweep {

struct FigurePair {
  double x = 0.0;  //!< e.g. crawl time [s]
  double y = 0.0;  //!< e.g. the Station's peak acceleration [g]
};

//! Indices into `points` of the non-dominated ones (p dominates q when p.x <= q.x and
//! p.y <= q.y and p differs from q), in increasing x. Equal points are all kept.
std::vector<std::size_t> pareto_front(const std::vector<FigurePair>& points);

}  // namespace tecs::sweep
