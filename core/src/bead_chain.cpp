#include "tecs/core/bead_chain.hpp"

#include <string>

#include "tecs/core/signals.hpp"

namespace tecs::core {

double tether_mass_kg(const Segment& s) {
  const double length_m = s.natural_length_m ? *s.natural_length_m : s.stretched_length_m.value_or(0.0);
  return s.material.linear_density_kg_per_m * length_m;
}

namespace {
Body bead(const Segment& s, std::size_t k, double mass_kg) {
  Body b;
  b.name = s.name + ".bead" + std::to_string(k);
  b.mass_kg = mass_kg;
  b.frontal_area_m2 = 0.0;
  b.bead = true;
  return b;
}

Segment link(const Segment& s, std::size_t k, std::size_t lower, std::size_t links) {
  Segment l = s;
  l.name = s.name + ".link" + std::to_string(k);
  l.lower = lower;
  l.upper = lower + 1;
  if (l.natural_length_m) *l.natural_length_m /= static_cast<double>(links);
  if (l.stretched_length_m) *l.stretched_length_m /= static_cast<double>(links);
  l.reel.reset();
  l.beads = 0;
  return l;
}
}  // namespace

BeadChain expand_beads(const Scenario& sc) {
  BeadChain b;
  b.chain = sc;
  b.chain.bodies.clear();
  b.chain.segments.clear();
  const std::size_t station = reference_body_index(sc);
  for (std::size_t i = 0; i < sc.bodies.size(); ++i) {
    Body body = sc.bodies[i];
    // Half a link of each beaded neighbour segment rides on the body.
    for (std::size_t j : {i - 1, i}) {
      if (j >= sc.segments.size() || sc.segments[j].beads == 0) continue;  // i - 1 wraps for i = 0
      body.mass_kg += tether_mass_kg(sc.segments[j]) / (2.0 * static_cast<double>(sc.segments[j].beads + 1));
    }
    b.body_node.push_back(b.chain.bodies.size());
    b.chain.bodies.push_back(body);
    if (i >= sc.segments.size()) break;
    const Segment& s = sc.segments[i];
    const std::size_t links = s.beads + 1;
    b.first_link.push_back(b.chain.segments.size());
    b.link_count.push_back(links);
    b.sensed_link.push_back(b.chain.segments.size() + (i < station ? links - 1 : 0));
    for (std::size_t k = 0; k < links; ++k) {
      b.chain.segments.push_back(link(s, k, b.chain.bodies.size() - 1, links));
      b.link_segment.push_back(i);
      if (k + 1 < links) b.chain.bodies.push_back(bead(s, k + 1, tether_mass_kg(s) / static_cast<double>(links)));
    }
    b.has_beads = b.has_beads || s.beads > 0;
  }
  return b;
}

}  // namespace tecs::core
