#pragma once
// The slow loop that holds the system's centre of mass at the Station (the paper: "the length
// of the lower tether is controlled in order to maintain the system CM at the SML"), on top of
// the crawler planner's m3/m1 feed-forward (which moves the CM back by as much as the crawl
// moves it, but knows nothing of stretch, heat or the dampers' offsets).
//
// Measured from navigation (positions relative to the Station): the CM is
// p_cm = sum m_i p_i / M, and the Station's height above it along the chain is
// delta = -p_cm . e, with e the unit vector from the lowest body to the highest. Lengthening
// the lowest segment by dL lowers body 0 against the rest and the CM by dL m_0/M, raising the
// Station above the CM by dL m_0/M (by -dL (1 - m_0/M) when the Station is body 0). The reel
// pays out natural length l: with T = 3 n^2 m_0 d the gravity-gradient tension of body 0 at d
// ~ L below the orbital centre, dL = dl (1 + eps) + L dT/EA = dl (1 + eps) + eps dL, so
// dL/dl = (1 + eps)/(1 - eps), eps = T/EA from the load cell (6e-3 on the paper's lower
// tether). With s = (m_0/M)(1 + eps)/(1 - eps) the loop's rate on the lowest reel is
//
//   l' = -delta / (s tau),   so that   delta' = -delta / tau   (one real pole at -1/tau).
//
// Bandwidth. On the lowest segment (stiffness k, reduced mass mu, w^2 = k/mu) the paper's PD
// damper (longitudinal_damper.hpp) gives mu L'' = -k (L - l_ref) - (2 zeta k/w)(L' - l_ref'),
// the hold's rate counted as feed-forward (the damper does not fight it), and the hold moves
// l_ref' = -(L - L*)/tau (delta = s (L - L*) for this segment's motion). With e = L - L* the
// characteristic polynomial is
//
//   s^3 + 2 zeta w s^2 + w^2 (1 + 2 zeta/(w tau)) s + w^2/tau = 0.
//
// For w tau >> 1 one root is -1/tau (the hold), and the pair s0 = w(-zeta + i sqrt(1-zeta^2))
// moves by  Delta = (1/(2 tau)) (1 + i zeta/sqrt(1-zeta^2)): its real part rises by 1/(2 tau),
// so the damping ratio becomes  zeta - 1/(2 w tau). The lower tether of the paper's chain
// (10.5 km, EA 61.6 kN, mu 9.7 t) has w = 0.0246 rad/s; tau = 1e4 s (the default, 1.8 orbits)
// takes zeta from 0.900 to 0.898. configure refuses a tau that would lower it by more than
// kMaxDampingRatioLoss. What the hold does not follow: thermal and libration changes of the
// CM at the orbital rate (1.1e-3 rad/s = 11/tau) pass nearly whole; it removes the DC and the
// drift, which is what sets the Station's longitudinal DC.
//
// The dampers' own offsets. The Coriolis dampers (coriolis_damper.hpp) set length offsets of
// tens of metres during a crawl: the elevator's lateral term moves it along its tether, the
// libration terms pay out each tether at its reel. Each moves the CM against the Station
// (0.6 m along the chain in the paper's crawl, 2.3e-7 g of longitudinal gradient at the
// Station: more than half its DC), faster than a loop this slow can follow. Where the hold is
// on, the paper's reel controller makes them neutral: the lowest reel's Coriolis rate is the
// counterweight of every other segment's, -sum_{j>=1} c_j r_j / c_0, with c_j the Station's
// rise above the CM per metre paid out on segment j (station_height_per_length; the stretch's
// (1 + eps)/(1 - eps), 1 %, left out). On the paper's chain that gives the lower tether the
// upper tether's libration offset times m4/m1 (= 1, against its own 10.5/10 of it), so the
// libration damping is what it was to 5 %.

#include <span>

#include "tecs/controllers/chain_parameters.hpp"
#include "tecs/core/scenario.hpp"
#include "tecs/core/signals.hpp"

namespace tecs::controllers {

//! The largest loss of the lowest segment's damping ratio the hold may cause (1/(2 w tau)).
inline constexpr double kMaxDampingRatioLoss = 0.01;

//! The Station's height above the system's centre of mass along the chain, from navigation
//! [m]: the bodies, and each tether with mass (ChainParameters::tether_masses_kg) at the
//! midpoint of its bodies. Real-time safe.
double station_height_above_centre_of_mass(const core::SensorFrame& frame, const ChainParameters& chain);

//! c_j: how far the Station rises above the CM per metre of natural length paid out on
//! segment j [-]: the mass the segment carries away from the Station over the total, + below
//! the Station, - above it. Real-time safe.
double station_height_per_length(const ChainParameters& chain, std::size_t segment);

//! The rate on the lowest segment that leaves the CM where the rates of every other segment
//! would move it: -sum_{j>=1} c_j r_j / c_0 [m/s]. Real-time safe.
double counterweight_rate(std::span<const double> segment_rates_m_per_s, const ChainParameters& chain);

class CentreOfMassHold {
 public:
  //! Throws ControlError naming control.centre_of_mass_time_constant_s when the loop would
  //! take more than kMaxDampingRatioLoss from the lowest segment's damping ratio, or when the
  //! chain has no reel on its lowest segment. Not real-time safe.
  CentreOfMassHold(const core::Scenario& scenario, const ChainParameters& chain);
  CentreOfMassHold() = default;

  //! The lowest reel's rate [m/s] for this frame (zero when the hold is off). Real-time safe.
  double rate_m_per_s(const core::SensorFrame& frame, const ChainParameters& chain) const;
  bool enabled() const { return enabled_; }
  double time_constant_s() const { return time_constant_s_; }

 private:
  bool enabled_ = false;
  double time_constant_s_ = 0.0;
  double station_height_per_length_ = 0.0;   //!< c_0 [-]
  double lowest_frequency_rad_per_s_ = 0.0;  //!< w of the lowest segment at its initial length
};

}  // namespace tecs::controllers
