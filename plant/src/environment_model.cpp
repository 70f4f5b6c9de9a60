#include "tecs/plant/environment_model.hpp"

#include <cmath>

#include "tecs/plant/epoch.hpp"
#include "tecs/plant/geodetic.hpp"

namespace tecs::plant {

EnvironmentModel::EnvironmentModel(const core::Scenario& sc)
    : settings_(sc.environment), atmosphere_(SpaceWeather{sc.environment.f107_sfu, sc.environment.f107_mean_sfu, sc.environment.kp}) {
  if (sc.orbit.epoch_utc) {
    epoch_days_ = julian_date_from_iso8601(*sc.orbit.epoch_utc) - kJulianDateJ2000;
  } else if (sc.orbit.sun_ecliptic_longitude_rad) {
    fixed_sun_ = true;
    epoch_days_ = days_when_sun_at_longitude(*sc.orbit.sun_ecliptic_longitude_rad);
    fixed_sun_position_ = low_precision_sun(epoch_days_);
    fixed_sun_position_.ecliptic_longitude_rad = *sc.orbit.sun_ecliptic_longitude_rad;
    fixed_sun_position_.direction =
        sun_direction_at_longitude(fixed_sun_position_.ecliptic_longitude_rad, fixed_sun_position_.obliquity_rad);
  }
}

double EnvironmentModel::days_since_j2000(double t_s) const { return epoch_days_ + t_s / kSecondsPerDay; }

void EnvironmentModel::refresh_sun(double t_s) const {
  if (t_s == sun_t_s_) return;
  if (!fixed_sun_ || std::isnan(sun_t_s_)) {
    sun_ = fixed_sun_ ? fixed_sun_position_ : low_precision_sun(days_since_j2000(t_s));
    sun_declination_rad_ = sun_.declination_rad();
  }
  sun_t_s_ = t_s;
}

void EnvironmentModel::refresh_date(double t_s) const {
  if (t_s == date_t_s_) return;
  date_ = atmosphere_date(days_since_j2000(t_s) + (kJulianDateJ2000 - kJulianDate1958));
  date_t_s_ = t_s;
}

const SunPosition& EnvironmentModel::sun(double t_s) const {
  refresh_sun(t_s);
  return sun_;
}

double EnvironmentModel::solar_flux_W_per_m2(double t_s) const {
  const double au = sun(t_s).distance_m / kAstronomicalUnit_m;
  return settings_.solar_flux_W_per_m2 / (au * au);
}

AtmosphereSample EnvironmentModel::air(const Eigen::Vector3d& r, double t_s) const {
  refresh_sun(t_s);
  refresh_date(t_s);
  const GeodeticPoint g = geodetic_from_cartesian(r);
  const Eigen::Vector3d& s = sun_.direction;
  AtmospherePoint p;
  p.height_m = g.height_m;
  p.latitude_rad = g.latitude_rad;
  // H = RA(r) - RA(sun), from the components in the equatorial plane.
  p.sun_hour_angle_rad = std::atan2(s.x() * r.y() - s.y() * r.x(), s.x() * r.x() + s.y() * r.y());
  p.sun_declination_rad = sun_declination_rad_;
  return atmosphere_.sample(p, date_);
}

Illumination EnvironmentModel::illumination(const Eigen::Vector3d& r, double t_s) const {
  return plant::illumination(settings_.shadow_model, r, sun(t_s).position_m());
}

ShadowMargins EnvironmentModel::shadow_margins(const Eigen::Vector3d& r, double t_s) const {
  return plant::shadow_margins(settings_.shadow_model, r, sun(t_s).position_m());
}

}  // namespace tecs::plant
