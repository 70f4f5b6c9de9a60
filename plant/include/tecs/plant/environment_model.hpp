#pragma once
// The environment the chain moves through, at sim time t (s from the scenario's epoch): the
// Sun, the Earth's shadow, the atmosphere. Shared by the drag force, the thermal model, the
// terminator events and the measurements.
//
// Epoch and Sun (orbit section of the scenario):
//  - orbit.epoch_utc given: t = 0 at that UTC time; the Sun follows the Almanac's
//    low-precision ephemeris (sun_ephemeris.hpp) through the run.
//  - orbit.sun_ecliptic_longitude_deg given: the Sun stays at that longitude (the paper: "the
//    sun is at the summer solstice"), at the distance it has then; the epoch, which the
//    atmosphere's seasonal terms need, is the instant of the year from the March equinox of
//    2000 at which the ephemeris Sun reaches that longitude (90 deg: 2000-06-21 ~01:48 UTC).
//  - neither: t = 0 at J2000.0 (2000-01-01T12:00:00Z) and the ephemeris Sun.
// The Sun and the atmosphere's date terms are computed once per distinct t and reused by every
// body and segment evaluated at that t (the integrators evaluate the whole chain at one t);
// each only when something asks for it.

#include <limits>

#include <Eigen/Core>

#include "tecs/core/scenario.hpp"
#include "tecs/plant/earth_shadow.hpp"
#include "tecs/plant/jacchia_roberts.hpp"
#include "tecs/plant/sun_ephemeris.hpp"

namespace tecs::plant {

class EnvironmentModel {
 public:
  explicit EnvironmentModel(const core::Scenario& scenario);

  const core::Environment& settings() const { return settings_; }
  const JacchiaRoberts& atmosphere() const { return atmosphere_; }
  bool fixed_sun() const { return fixed_sun_; }
  //! Days from J2000.0 of sim time t (UTC) [days].
  double days_since_j2000(double t_s) const;

  //! The Sun at sim time t (ECI).
  const SunPosition& sun(double t_s) const;
  //! Solar flux at the Earth at sim time t: I_1au (1 au / d)^2 [W/m^2].
  double solar_flux_W_per_m2(double t_s) const;

  //! The atmosphere at ECI position r [m]: geodetic height and latitude, the Sun's hour angle.
  AtmosphereSample air(const Eigen::Vector3d& position_m, double t_s) const;
  double air_density_kg_per_m3(const Eigen::Vector3d& position_m, double t_s) const { return air(position_m, t_s).density_kg_per_m3; }

  Illumination illumination(const Eigen::Vector3d& position_m, double t_s) const;
  ShadowMargins shadow_margins(const Eigen::Vector3d& position_m, double t_s) const;

 private:
  void refresh_sun(double t_s) const;
  void refresh_date(double t_s) const;

  core::Environment settings_;
  JacchiaRoberts atmosphere_;
  bool fixed_sun_ = false;
  double epoch_days_ = 0.0;  //!< days from J2000.0 at t = 0
  SunPosition fixed_sun_position_;
  mutable double sun_t_s_ = std::numeric_limits<double>::quiet_NaN();  //!< time of sun_
  mutable SunPosition sun_;
  mutable double sun_declination_rad_ = 0.0;
  mutable double date_t_s_ = std::numeric_limits<double>::quiet_NaN();  //!< time of date_
  mutable AtmosphereDate date_;
};

}  // namespace tecs::plant
