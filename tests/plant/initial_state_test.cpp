// The initial state: the radial equilibrium placed on the orbit, turning rigidly.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "tecs/core/orbit_geometry.hpp"
#include "tecs/plant/initial_state.hpp"
#include "test_systems.hpp"

namespace tecs::plant {
namespace {

// The aligned state turns at the equilibrium rate about the orbit normal, CM at R0.
TEST(InitialState, AlignedChainTurnsRigidly) {
  const core::Scenario sc = testing::paper_chain(10.0, 10.0, 0.1);
  const InitialState init = make_initial_state(sc);
  const Eigen::Vector3d h = core::orbit_normal(sc.orbit.inclination_rad, sc.orbit.raan_rad);
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector3d r = init.state.segment<3>(static_cast<Eigen::Index>(3 * i));
    const Eigen::Vector3d v = init.state.segment<3>(static_cast<Eigen::Index>(12 + 3 * i));
    EXPECT_NEAR((v - (init.equilibrium.rate_rad_per_s * h).cross(r)).norm(), 0.0, 1e-9);
    EXPECT_NEAR(r.dot(h), 0.0, 1e-6);
  }
}

}  // namespace
}  // namespace tecs::plant
