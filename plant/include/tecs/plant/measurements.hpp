#pragma once
// The plant's derived outputs at one instant (the paper's "Degrees of Freedom" and
// "Accelerations"): CM and CMRF, libration, segment lengths and tensions, lateral deflections,
// SBRF, and the accelerometer model.
//
// Accelerometer model: an accelerometer on body i measures its specific force, the sum of
// every non-gravitational force on it (tensions, drag, ...) divided by its mass, taken from
// the forces themselves and never from differentiated positions. It is projected on SBRF:
// front (x_SB), side (y_SB), longitudinal (z_SB, along the chain toward the Earth). A body
// above the orbital centre is pulled toward the Earth by its tethers, so its longitudinal
// reading is positive and about 3 Omega^2 d for a distance d above that centre.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "tecs/core/chain_geometry.hpp"
#include "tecs/core/orbit_geometry.hpp"
#include "tecs/plant/terminator_events.hpp"

namespace tecs::plant {

struct BodyMeasurement {
  Eigen::Vector3d position_cmrf_m;               //!< relative to the CM, CMRF axes [m]
  Eigen::Vector3d velocity_cmrf_m_per_s;         //!< relative to the CM, seen in the turning CMRF [m/s]
  Eigen::Vector3d specific_force_eci_m_per_s2;   //!< [m/s^2]
  Eigen::Vector3d specific_force_sbrf_m_per_s2;  //!< front, side, longitudinal [m/s^2]
};

struct SegmentMeasurement {
  double length_m = 0.0;             //!< distance between its two bodies [m]
  double length_rate_m_per_s = 0.0;  //!< [m/s]
  double deployed_length_m = 0.0;    //!< natural length at reference temperature, l_0 [m]
  double natural_length_m = 0.0;     //!< natural length at the current temperature, l_n [m]
  double tension_N = 0.0;            //!< [N], >= 0
  double temperature_K = 0.0;        //!< [K]
  double reel_rate_m_per_s = 0.0;    //!< dl_0/dt from reel and crawler together [m/s]
};

struct Measurements {
  std::int64_t tick = 0;
  std::int64_t time_ns = 0;                //!< sim time [ns]
  core::InertialState center_of_mass;      //!< ECI
  double center_of_mass_altitude_m = 0.0;  //!< |r_cm| - equatorial radius [m]
  Eigen::Matrix3d eci_from_cmrf = Eigen::Matrix3d::Identity();
  core::ChainGeometry geometry;  //!< in CMRF axes
  std::vector<BodyMeasurement> bodies;
  std::vector<SegmentMeasurement> segments;
  double crawler_travel_m = 0.0;      //!< natural length travelled up the tether since t = 0 [m]
  double crawler_rate_m_per_s = 0.0;  //!< [m/s]
  //! Fraction of the Sun's disc seen from the CM (environment.shadow_model), 0..1 [-].
  double illumination_fraction = 1.0;
  //! Every terminator crossing of the CM since t = 0, oldest first (terminator_events.hpp).
  std::vector<TerminatorEvent> terminator_events;
};

}  // namespace tecs::plant
