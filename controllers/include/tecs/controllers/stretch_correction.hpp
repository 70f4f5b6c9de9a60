#pragma once
// The elastic-stretch correction of a maneuver (the paper's "Elevator's Control": "the total
// traveled length must be corrected for the elastic deformation of the tether ... computed
// before starting the maneuver"). The crawler moves natural length; the distance that results
// depends on how the new tensions stretch the segments. The natural travel D that puts the
// elevator at the target distance from the Station is found from the radial equilibrium
// (core/radial_equilibrium.hpp) of the chain after the move — the elevator's segment below
// longer by D, the one above shorter by D, the lower tether longer by (m_elevator/m_lowest) D
// when the centre of mass is compensated, its length solved to put the CM at the Station where
// the reel controller holds it there (control.centre_of_mass_hold) — by a secant search on D
// to 1e-6 m.

#include "tecs/controllers/chain_parameters.hpp"
#include "tecs/core/scenario.hpp"
#include "tecs/core/signals.hpp"

namespace tecs::controllers {

struct StretchCorrection {
  double natural_travel_m = 0.0;   //!< crawler travel in natural length [m]
  double distance_before_m = 0.0;  //!< Station–elevator distance at equilibrium now [m]
  double distance_after_m = 0.0;   //!< ... after the travel (= the target to 1e-6 m) [m]
  //! The lower reel's feed-forward per metre of natural travel [-]: m3/m1 (the paper), or,
  //! where the reel controller holds the CM at the Station, the change of the lowest segment's
  //! natural length between the two equilibria with the CM there over the natural travel
  //! (m3/m1 plus what the new tensions' stretch moves the CM: 0.505 on the paper's crawl). 0
  //! when the CM is not compensated.
  double lowest_segment_per_travel = 0.0;
  int iterations = 0;
};

//! Shortest natural length the maneuver may leave on either segment of the elevator [m].
inline constexpr double kMinimumSegmentAfterManeuver_m = 10.0;

//! Throws ControlError when the target is not finite, not positive, or beyond the tether.
StretchCorrection correct_for_stretch(const core::Scenario& scenario, const ChainParameters& chain, const core::SensorFrame& now,
                                      double target_distance_m, bool compensate);

//! Compensation ratio of the lower reel, m_elevator / m_lowest (the paper's m3/m1).
double compensation_ratio(const ChainParameters& chain);

}  // namespace tecs::controllers
