#pragma once
// Initial state of the chain: the radial equilibrium (core/radial_equilibrium.hpp) placed on
// the scenario's orbit along the local vertical, turning at the equilibrium rate, then tilted
// rigidly by the scenario's libration angles and given its velocity offsets (ORF axes). With
// beads (core/bead_chain.hpp) the state is the expanded chain's, every bead on the vertical.

#include <Eigen/Core>

#include "tecs/core/bead_chain.hpp"
#include "tecs/core/radial_equilibrium.hpp"
#include "tecs/core/scenario.hpp"

namespace tecs::plant {

using core::RadialEquilibrium;

struct InitialState {
  Eigen::VectorXd state;          //!< ChainModel layout [r..., v..., T...] (ECI, K), per node and link
  RadialEquilibrium equilibrium;  //!< per scenario body and segment
};

InitialState make_initial_state(const core::Scenario& scenario);
InitialState make_initial_state(const core::BeadChain& beads);

}  // namespace tecs::plant
