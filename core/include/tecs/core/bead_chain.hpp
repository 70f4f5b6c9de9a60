#pragma once
// Tethers with mass (issue 17): a segment with `beads: N > 0` is divided into N + 1 equal
// links joined by N lumped beads, the classical lumped-mass string. Its mass mu l_0 (linear
// density times natural length) goes mu l_0/(N+1) to each bead and mu l_0/(2(N+1)) to each end
// body (the half links at the ends), so the chain's mass is exact and the tether's own CM is
// at its midpoint, and a taut string of N beads has the modes of the discrete string,
//
//   omega_k = 2 (c / dl) sin(k pi / (2 (N + 1))),   c = sqrt(T / mu),  dl = l / (N + 1),
//
// which tend to k pi c / l as N grows (the 1st within 1 % from N = 5).
//
// The expanded chain is a Scenario of its own: beads are bodies without drag area (the wire's
// drag is tether drag, per link, when environment.tether_drag is on), links are segments with
// their segment's material (EA, CTE, Eq. (2) per link), so the plant's model, equilibrium,
// drag and heating apply to it unchanged. Reels and the crawler still act on the scenario's
// segments; each segment's natural length (and its rate) is shared equally by its links, and
// the beads keep their masses: exact for the centimetres of station keeping, a misplacement of
// mu x travel for a crawl (the crawl scenario ships without beads). With no beads anywhere the
// expansion is the scenario itself.

#include <cstddef>
#include <vector>

#include "tecs/core/scenario.hpp"

namespace tecs::core {

struct BeadChain {
  Scenario chain;                         //!< bodies = nodes (bodies and beads), segments = links
  std::vector<std::size_t> body_node;     //!< per scenario body: its node in `chain`
  std::vector<std::size_t> first_link;    //!< per scenario segment: its first link
  std::vector<std::size_t> link_count;    //!< per scenario segment: beads + 1
  std::vector<std::size_t> link_segment;  //!< per link: its scenario segment
  //! Per scenario segment: the link whose tension its sensor reads, the one at the end nearer
  //! the reference body (the Station, where the reels are).
  std::vector<std::size_t> sensed_link;
  bool has_beads = false;
};

BeadChain expand_beads(const Scenario& scenario);

//! Mass of a segment's tether, mu l_0 [kg] (l_0 natural, or stretched if that is what is given).
double tether_mass_kg(const Segment& segment);

}  // namespace tecs::core
