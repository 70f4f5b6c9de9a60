#pragma once
// Atmospheric density: the Jacchia-Roberts model (Jacchia 1970/71 temperatures and
// composition, Roberts 1971 analytic integration), the model behind the paper's "analytical
// fit of Jacchia's density model" (its refs. 8 and 9). Heights are geodetic ("the Earth's
// oblateness is also considered"). Constants: plant/src/jacchia_constants.hpp.
//
// Exospheric temperature (Jacchia 1970 Eqs. 14-17, 18/20):
//   T_c    = 379 + 3.24 F_bar + 1.3 (F - F_bar)                     night minimum, Kp = 0
//   theta  = |phi + delta|/2,  eta = |phi - delta|/2,  tau = H - 37 deg + 6 deg sin(H + 43 deg)
//   T_l    = T_c [1 + 0.3 (sin^2.2 theta + (cos^2.2 eta - sin^2.2 theta) cos^3(tau/2))]
//   T_inf  = T_l + 28 Kp + 0.03 e^Kp   (z >= 200 km),   T_l + 14 Kp + 0.02 e^Kp   (z < 200 km)
//   phi geodetic latitude, delta Sun declination, H the Sun's hour angle at the point
//   (tau wrapped to [-pi, pi]), F and F_bar the daily and 81-day mean F10.7 [sfu].
// Temperature profile: Tx = 371.6678 + 0.0518806 T_inf - 294.3505 exp(-0.00216222 T_inf) at
//   125 km; below it, jacchia_lower_thermosphere.hpp; above it
//   T(z) = T_inf - (T_inf - Tx) exp[-(Tx - T1)/(T_inf - Tx) (z - 125)/35 l(T_inf)/(Ra + z)].
// Density above 125 km (Roberts Eq. 25), each constituent i of mass M_i from its density at
// 125 km (Roberts' fits in T_inf):
//   n_i(z) = n_i(125) (Tx/T)^(1 + alpha_i + gamma_i) ((T_inf - T)/(T_inf - Tx))^gamma_i
//   gamma_i = M_i g0 Ra^2 35 (T_inf - Tx) / (R* l T_inf (Tx - T1) (Ra + 125))
//   hydrogen above 500 km: log10 n_H(500) = 73.13 - (39.4 - 5.5 log10 T500) log10 T500, then
//   the same law from 500 km.
// Corrections to log10 rho (Jacchia 1971):
//   geomagnetic (z < 200 km):  0.012 Kp + 1.2e-5 e^Kp
//   semiannual:   f(z) g(t),  f = (5.876e-7 z^2.331 + 0.06328) e^(-0.002868 z),
//                 g = 0.02835 + (0.3817 + 0.17829 sin(2 pi tau_SA + 4.137)) sin(4 pi tau_SA + 4.259),
//                 tau_SA = Phi + 0.09544 ([1/2 (1 + sin(2 pi Phi + 6.035))]^1.65 - 1/2),
//                 Phi = (days since 1958-01-01) / 365.2422
//   seasonal-latitudinal:  0.014 (z - 90) exp(-0.0013 (z - 90)^2) sin(2 pi Phi + 1.72) sin phi |sin phi|
//   helium, above 125 km (log10 n_He):  0.65 |delta / epsilon| (sin^3(pi/4 - phi delta / (2 |delta|)) - 0.35355)
// Valid from 90 km; above 2500 km the density is taken as 0 (the model's top).

#include <string>

namespace tecs::plant {

//! Solar and geomagnetic activity, held constant over a run.
struct SpaceWeather {
  double f107_sfu = 150.0;       //!< daily 10.7 cm solar flux F [sfu = 1e-22 W/(m^2 Hz)]
  double f107_mean_sfu = 150.0;  //!< its 81-day centred mean F_bar [sfu]
  double kp = 3.0;               //!< planetary geomagnetic index Kp [-], 0..9
};

//! Where the density is wanted, and the Sun seen from there.
struct AtmospherePoint {
  double height_m = 0.0;             //!< geodetic height [m]
  double latitude_rad = 0.0;         //!< geodetic latitude phi [rad]
  double sun_hour_angle_rad = 0.0;   //!< H = right ascension of the point - that of the Sun [rad]
  double sun_declination_rad = 0.0;  //!< delta [rad]
};

//! The date-only factors of the seasonal terms (atmosphere_date()).
struct AtmosphereDate {
  double semiannual_g = 0.0;   //!< g(t) of the semiannual variation [-]
  double seasonal_sine = 0.0;  //!< sin(2 pi Phi + 1.72) of the seasonal-latitudinal variation [-]
};

//! The seasonal factors at a date given in days since 1958-01-01T00:00 UTC.
AtmosphereDate atmosphere_date(double days_since_1958);

struct AtmosphereSample {
  double density_kg_per_m3 = 0.0;         //!< [kg/m^3]
  double temperature_K = 0.0;             //!< T(z) [K]
  double exospheric_temperature_K = 0.0;  //!< T_inf [K]
};

class JacchiaRoberts {
 public:
  explicit JacchiaRoberts(SpaceWeather weather);

  //! Density and temperatures at a point; throws std::domain_error below 90 km.
  AtmosphereSample sample(const AtmospherePoint& point, const AtmosphereDate& date) const;
  double density_kg_per_m3(const AtmospherePoint& point, const AtmosphereDate& date) const { return sample(point, date).density_kg_per_m3; }
  //! T_inf [K] at a point (the geomagnetic term depends on whether the height is below 200 km).
  double exospheric_temperature_K(const AtmospherePoint& point) const;
  const SpaceWeather& weather() const { return weather_; }

  static constexpr double kFloor_m = 90e3;      //!< lowest height of the model [m]
  static constexpr double kCeiling_m = 2500e3;  //!< above it the density is 0 [m]

 private:
  SpaceWeather weather_;
  double night_minimum_K_;  //!< T_c [K]
  double exp_kp_;           //!< e^Kp
};

}  // namespace tecs::plant
