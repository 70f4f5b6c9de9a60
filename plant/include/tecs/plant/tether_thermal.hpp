#pragma once
// Heat balance of a tether segment, Eq. (2) of the paper, per unit length of a wire of radius
// r (volume density rho, specific heat c: rho c pi r^2 is the linear density times c):
//
//   dT/dt = [ 2 r alpha I_inc                       direct sunlight on the projected width 2r
//           + 2 pi r f alpha a I cos(gamma)         Earth albedo
//           + 2 pi r f alpha_bar sigma T_E^4        Earth infrared
//           - 2 pi r eps sigma T^4 ]                emission
//           / (rho c pi r^2)                                                           Eq. (2)
//
//   I_inc = nu I sin(beta): beta the angle between the Sun and the wire, nu the fraction of
//   the Sun's disc seen (0 in umbra, partial in penumbra: "I_sun and I_sun,inc are equal to
//   zero during the eclipses"); gamma the Sun's zenith angle at the wire (cos gamma < 0 on the
//   night side gives no albedo); f the view factor of the wire to the Earth
//   (wire_view_factor.hpp).
//
// The paper prints the albedo term as a I alpha r f cos(gamma). With one view factor for
// albedo and infrared, as the paper defines it, a diffusely lit Earth reflecting a I cos(gamma)
// delivers 2 pi r f alpha a I cos(gamma) to a cylinder, the same geometry as the infrared term
// 2 pi r f alpha_bar sigma T_E^4; this code uses that form (docs/physics.md).

namespace tecs::plant {

//! What the wire is: its radius and surface, and its heat capacity per unit length.
struct WireThermalProperties {
  double radius_m = 1.0e-3;                //!< r [m]
  double solar_absorptivity = 0.75;        //!< alpha [-]
  double infrared_absorptivity = 0.5;      //!< alpha_bar [-]
  double emissivity = 0.5;                 //!< eps [-]
  double heat_capacity_J_per_mK = 12.125;  //!< rho c pi r^2 = linear density x c [J/(m K)]
};

//! What the wire sees at one instant.
struct WireRadiation {
  double solar_flux_W_per_m2 = 0.0;             //!< I at the wire's distance from the Sun [W/m^2]
  double sunlit_fraction = 1.0;                 //!< nu, fraction of the Sun's disc seen [-]
  double sin_sun_to_axis = 1.0;                 //!< sin(beta) [-]
  double cos_sun_zenith = 0.0;                  //!< cos(gamma) [-]
  double view_factor = 0.0;                     //!< f [-]
  double earth_albedo = 0.3;                    //!< a [-]
  double earth_infrared_temperature_K = 255.0;  //!< T_E [K]
};

//! The four terms of Eq. (2)'s numerator [W/m]: each absorbed or emitted per unit length.
struct WireHeatFlows {
  double solar_W_per_m = 0.0;
  double albedo_W_per_m = 0.0;
  double infrared_W_per_m = 0.0;
  double emitted_W_per_m = 0.0;  //!< >= 0, a loss
  double net_W_per_m() const { return solar_W_per_m + albedo_W_per_m + infrared_W_per_m - emitted_W_per_m; }
};

WireHeatFlows wire_heat_flows(const WireThermalProperties& wire, const WireRadiation& seen, double temperature_K);

//! dT/dt [K/s] of Eq. (2).
double wire_temperature_rate_K_per_s(const WireThermalProperties& wire, const WireRadiation& seen, double temperature_K);

//! T at which emission balances what is absorbed: (absorbed / (2 pi r eps sigma))^(1/4) [K].
double wire_equilibrium_temperature_K(const WireThermalProperties& wire, const WireRadiation& seen);

//! Time constant [s] of small departures from equilibrium temperature T: the heat capacity over
//! the emission's slope, rho c pi r^2 / (8 pi r eps sigma T^3).
double wire_thermal_time_constant_s(const WireThermalProperties& wire, double temperature_K);

}  // namespace tecs::plant
