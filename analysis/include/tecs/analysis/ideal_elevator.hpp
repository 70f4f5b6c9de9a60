#pragma once
// The "ideal unperturbed" elevator of the paper's Fig. 6c-d: "an elevator that moves without
// perturbing the system". Here that means: the chain stays a rigid line on the local vertical
// (no libration, no lateral or longitudinal vibration, no drag or J2 perturbation), its
// orbital centre on a circular orbit of rate Ω, and the elevator is carried along that line at
// the distance d(t) above the orbital centre that the run actually shows.
//
// Derivation. In Hill's frame at the orbital centre (r radially out, y along track, rotating at
// Ω), a body with specific non-gravitational force f (what an accelerometer reads) obeys
//     r̈ − 2Ω ẏ − 3Ω² r = f_r,     ÿ + 2Ω ṙ = f_y,     z̈ + Ω² z = f_z.
// On the rigid vertical, y ≡ z ≡ 0 and r = d(t), so the tether and the crawler must supply
//     f_y = 2Ω ḋ                   front: the Coriolis force of the climb, forward when climbing;
//     −f_r = 3Ω² d − d̈             longitudinal (toward the Earth, SBRF z): the gravity gradient,
//                                  less the crawl's own acceleration along the tether;
//     f_z = 0                      side.
// The ideal longitudinal is 3Ω²d(t) (the quasi-static g-level, the quantity the maneuver
// tunes); 3Ω²d − d̈ adds the crawl's acceleration and is drawn with it. d = −z_el + I/(M R0):
// the elevator's height above the CM (CMRF z is toward the Earth) plus the orbital centre's
// depth below the CM (orbital_centre.hpp). ḋ and d̈ are central differences of d (one-sided
// at the ends).

#include <string>
#include <vector>

#include "tecs/analysis/run_data.hpp"

namespace tecs::analysis {

struct IdealElevator {
  double omega_rad_per_s = 0.0;                 //!< Ω used [rad/s]
  bool from_orbital_centre = false;             //!< false: d from the CM (no masses known)
  std::vector<double> distance_from_station_m;  //!< |r_el − r_st| (CMRF positions) [m]
  std::vector<double> height_m;                 //!< d(t), above the orbital centre [m]
  std::vector<double> speed_m_per_s;            //!< ḋ [m/s]
  std::vector<double> acceleration_m_per_s2;    //!< d̈ [m/s^2]
  std::vector<double> front_g;                  //!< 2Ω ḋ / g0 [g]
  std::vector<double> long_g;                   //!< 3Ω² d / g0 [g]
  std::vector<double> long_with_crawl_g;        //!< (3Ω² d − d̈) / g0 [g]
};

//! Central-difference derivative of x sampled every dt (one-sided at the ends); needs ≥ 2 samples.
std::vector<double> derivative(const std::vector<double>& x, double dt_s);

//! The ideal elevator for the run's actual elevator and Station positions (columns
//! BODY.cmrf_{x,y,z}[m]).
IdealElevator ideal_elevator(const RunData& run, const std::string& station, const std::string& elevator);

}  // namespace tecs::analysis
