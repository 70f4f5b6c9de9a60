#pragma once
// Radial relative equilibrium of the chain along the local vertical: "initially at rest and
// aligned with LV" (the paper's Numerical Results). Shared by the plant (its initial state) and
// the crawler planner (the elastic-stretch correction of a maneuver).
//
// Radial relative equilibrium, point-mass gravity: the bodies lie on the local vertical at
// radii rho_i, the centre of mass at R0 = Re + altitude, all turning at one rate w. Each body
// is at rest in the frame turning at w when its tensions balance gravity minus centrifugal:
//
//   f_i = m_i (w^2 rho_i - mu / rho_i^2)         (outward net of gravity and centrifugal)
//   sum_i f_i = 0   =>  w^2 = sum m_i mu/rho_i^2 / sum m_i rho_i
//   T_{N-2} = f_{N-1},  T_{j-1} = T_j + f_j     (segments from the top down)
//   L_j = l_n,j (1 + T_j / EA_j)                 (stretched length of a taut segment)
//
// Natural lengths given: iterate L -> rho -> w -> T -> L to a fixed point (the stretch is
// ~0.5 %, it converges in a handful of iterations). Stretched lengths given: one pass, and the
// natural length follows as l_n = L / (1 + T/EA). J2 is left out of this equilibrium (it is
// not constant along an inclined orbit); with J2 on the system starts librating gently.
//
// With initial.centre_of_mass_at_station the lowest segment's length (natural, or stretched if
// that is what is given) is a further unknown of the same fixed point, set each pass so that
// the Station's offset from the CM is zero: lengthening it by dL raises the Station above the
// CM by dL m_0/M. The paper: "the length of the lower tether is controlled in order to maintain
// the system CM at the SML". Without it the stretch leaves the CM ~0.1 m off the Station.

#include <cstddef>
#include <vector>

#include "tecs/core/scenario.hpp"

namespace tecs::core {

struct RadialEquilibrium {
  std::vector<double> offsets_m;           //!< per body, along the local vertical from the CM, up > 0 [m]
  double rate_rad_per_s = 0.0;             //!< w [rad/s]
  std::vector<double> stretched_length_m;  //!< per segment L_j [m]
  std::vector<double> deployed_length_m;   //!< per segment natural length at reference temperature [m]
  std::vector<double> tension_N;           //!< per segment [N]
  int iterations = 0;
};

//! The scenario's equilibrium, per scenario body and segment; with beads (bead_chain.hpp) it
//! is solved on the expanded chain (tether mass included) and collapsed: a segment's lengths
//! are its links' sums, its tension the one its sensor reads.
RadialEquilibrium solve_radial_equilibrium(const Scenario& scenario);

struct BeadChain;
//! The same per node and link of the expanded chain, the lowest tether's links sharing the
//! length that places the CM at the Station.
RadialEquilibrium solve_bead_chain_equilibrium(const BeadChain& beads);
//! Per node and link -> per scenario body and segment.
RadialEquilibrium collapse_beads(const BeadChain& beads, const RadialEquilibrium& nodes);
//! Any chain of point masses, its first `lowest_links` segments sharing the CM-placing length.
RadialEquilibrium solve_chain_equilibrium(const Scenario& chain, std::size_t lowest_links);

//! Axial stiffness EA [N] of a segment's material.
double axial_stiffness(const TetherMaterial& material);

}  // namespace tecs::core
