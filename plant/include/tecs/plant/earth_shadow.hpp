#pragma once
// The Earth's shadow: what fraction of the Sun's disc a point sees (the paper's "position of
// the terminator"), with two models chosen by environment.shadow_model.
//
//  - cylindrical: the shadow is the cylinder of radius Re behind the Earth along -s (s the
//    unit vector to the Sun): a point r is in umbra when r.s < 0 and |r - (r.s) s| < Re.
//    The light goes on and off at once; there is no penumbra.
//  - conical (Montenbruck & Gill, "Satellite Orbits", 3.4.2): seen from r, the Sun's disc has
//    apparent radius a = asin(R_sun / |r_sun - r|), the Earth's b = asin(Re / |r|), and their
//    centres are c = angle(-r, r_sun - r) apart.
//      c >= a + b        sunlit, fraction 1
//      c <= b - a        umbra, fraction 0
//      otherwise         penumbra: the overlap of two discs, x = (c^2 + a^2 - b^2) / (2c),
//                        y = sqrt(a^2 - x^2), A = a^2 acos(x/a) + b^2 acos((c - x)/b) - c y,
//                        fraction 1 - A / (pi a^2)
// The Earth is a sphere of equatorial radius here (oblateness and the atmosphere's refraction
// move the boundary by ~20 km at most, ~3 s in time).

#include <Eigen/Core>

#include "tecs/core/scenario.hpp"

namespace tecs::plant {

using ShadowModel = core::Environment::ShadowModel;

enum class ShadowRegion { sunlit, penumbra, umbra };

struct Illumination {
  double fraction = 1.0;  //!< of the Sun's disc seen, 0..1 [-]
  ShadowRegion region = ShadowRegion::sunlit;
};

//! Signed margins to the two shadow boundaries, > 0 outside: continuous functions of position
//! whose zeros are the terminator crossings. Conical: angles [rad]; cylindrical: distances
//! [m] from the shadow's edge, and penumbra == umbra.
struct ShadowMargins {
  double penumbra = 1.0;  //!< > 0: not in the penumbra or the umbra
  double umbra = 1.0;     //!< > 0: not in the umbra
};

Illumination illumination(ShadowModel model, const Eigen::Vector3d& position_m, const Eigen::Vector3d& sun_position_m);
ShadowMargins shadow_margins(ShadowModel model, const Eigen::Vector3d& position_m, const Eigen::Vector3d& sun_position_m);

}  // namespace tecs::plant
