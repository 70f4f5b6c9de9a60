#include "tecs/plant/jacchia_roberts.hpp"

#include <cmath>
#include <stdexcept>

#include "jacchia_constants.hpp"
#include "tecs/core/constants.hpp"
#include "tecs/plant/jacchia_lower_thermosphere.hpp"

namespace tecs::plant {

namespace {
using core::kPi;
using namespace jacchia;

constexpr double kDeg = core::kDegToRad;
constexpr double kObliquity_rad = 23.44 * kDeg;  //!< epsilon of the helium term
constexpr double kLn10 = 2.302585092994046;
constexpr double kGeomagneticSplit_km = 200.0;

double inflection_temperature_K(double tinf) { return kTxA + kTxB * tinf + kTxC * std::exp(kTxD * tinf); }

//! The exponent s(z) of the profile above 125 km: T = T_inf - (T_inf - Tx) e^-s. Kept apart
//! because T_inf - T = (T_inf - Tx) e^-s must not be taken as a difference of two near-equal
//! temperatures high up (s ~ 35 at 2500 km).
double profile_exponent(double z, double tinf, double tx, double l) {
  return (tx - kT1_K) / (tinf - tx) * (z - kZx_km) / (kZx_km - kZ1_km) * l / (kEarthRadius_km + z);
}

double upper_temperature_K(double tinf, double tx, double exponent) { return tinf - (tinf - tx) * std::exp(-exponent); }

//! log10 of the corrections to the total density that apply at every height (geomagnetic below
//! 200 km, semiannual, seasonal-latitudinal).
double log10_corrections(double z, double latitude, double kp, double exp_kp, const AtmosphereDate& date) {
  double c = z < kGeomagneticSplit_km ? 0.012 * kp + 1.2e-5 * exp_kp : 0.0;
  c += (5.876e-7 * std::pow(z, 2.331) + 0.06328) * std::exp(-0.002868 * z) * date.semiannual_g;
  const double s = std::sin(latitude);
  const double dz = z - kZ1_km;
  c += 0.014 * dz * std::exp(-0.0013 * dz * dz) * date.seasonal_sine * s * std::abs(s);
  return c;
}

//! Roberts' Eq. (25) for the five constituents, plus hydrogen above 500 km [g/cm^3].
double density_above_125_km_g_cm3(double z, double tinf, const AtmospherePoint& p) {
  const double tx = inflection_temperature_K(tinf);
  const double l = polynomial(kProfileLPolynomial, tinf);
  const double s_z = profile_exponent(z, tinf, tx, l);
  const double t = upper_temperature_K(tinf, tx, s_z);
  // gamma per g/mol of constituent mass.
  const double gamma = kG0 * kEarthRadius_km * kEarthRadius_km * (kZx_km - kZ1_km) * (tinf - tx) /
                       (kGasConstant * l * tinf * (tx - kT1_K) * (kEarthRadius_km + kZx_km));
  const double ln_tx_over_t = std::log(tx / t);
  const double ln_decay = -s_z;  // ln((T_inf - T)/(T_inf - Tx))
  // Helium's seasonal-latitudinal term (log10 n_He); zero when the Sun is on the equator.
  const double dec = p.sun_declination_rad;
  double helium_log10 = 0.0;
  if (dec != 0.0) {
    const double s = std::sin(0.25 * kPi - 0.5 * p.latitude_rad * (dec > 0.0 ? 1.0 : -1.0));
    helium_log10 = 0.65 * std::abs(dec) / kObliquity_rad * (s * s * s - 0.35355);
  }
  double density = 0.0;
  for (std::size_t i = 0; i < kConstituents; ++i) {
    const double m = kMolecularMass_g_mol[i];
    const double g = m * gamma;
    double log_n = kLn10 * polynomial(kLogDensity125Polynomial[i], tinf) + (1.0 + kThermalDiffusion[i] + g) * ln_tx_over_t + g * ln_decay;
    if (i == kHe) log_n += kLn10 * helium_log10;
    density += m * std::exp(log_n);
  }
  if (z > 500.0) {
    const double s_500 = profile_exponent(500.0, tinf, tx, l);
    const double t500 = upper_temperature_K(tinf, tx, s_500);
    const double lg = std::log10(t500);
    const double g = kHydrogenMass_g_mol * gamma;
    const double log_n = kLn10 * (73.13 - (39.4 - 5.5 * lg) * lg) + (1.0 + g) * std::log(t500 / t) - g * (s_z - s_500);
    density += kHydrogenMass_g_mol * std::exp(log_n);
  }
  return density / kAvogadro;
}
}  // namespace

AtmosphereDate atmosphere_date(double days_since_1958) {
  const double phi = days_since_1958 / 365.2422;
  const double tau = phi + 0.09544 * (std::pow(0.5 * (1.0 + std::sin(2.0 * kPi * phi + 6.035)), 1.65) - 0.5);
  AtmosphereDate d;
  d.semiannual_g = 0.02835 + (0.3817 + 0.17829 * std::sin(2.0 * kPi * tau + 4.137)) * std::sin(4.0 * kPi * tau + 4.259);
  d.seasonal_sine = std::sin(2.0 * kPi * phi + 1.72);
  return d;
}

JacchiaRoberts::JacchiaRoberts(SpaceWeather weather)
    : weather_(weather),
      night_minimum_K_(379.0 + 3.24 * weather.f107_mean_sfu + 1.3 * (weather.f107_sfu - weather.f107_mean_sfu)),
      exp_kp_(std::exp(weather.kp)) {}

double JacchiaRoberts::exospheric_temperature_K(const AtmospherePoint& p) const {
  const double theta = 0.5 * std::abs(p.latitude_rad + p.sun_declination_rad);
  const double eta = 0.5 * std::abs(p.latitude_rad - p.sun_declination_rad);
  const double h = p.sun_hour_angle_rad;
  const double tau = std::remainder(h - 37.0 * kDeg + 6.0 * kDeg * std::sin(h + 43.0 * kDeg), 2.0 * kPi);
  const double s = std::pow(std::sin(theta), 2.2);
  const double c = std::pow(std::cos(eta), 2.2);
  const double ch = std::cos(0.5 * tau);
  const double local = night_minimum_K_ * (1.0 + 0.3 * (s + (c - s) * ch * ch * ch));
  const bool low = p.height_m < kGeomagneticSplit_km * 1e3;
  return local + (low ? 14.0 * weather_.kp + 0.02 * exp_kp_ : 28.0 * weather_.kp + 0.03 * exp_kp_);
}

AtmosphereSample JacchiaRoberts::sample(const AtmospherePoint& p, const AtmosphereDate& date) const {
  if (!(p.height_m >= kFloor_m)) {
    throw std::domain_error("Jacchia-Roberts atmosphere: height " + std::to_string(p.height_m * 1e-3) +
                            " km is below the model's 90 km floor");
  }
  AtmosphereSample out;
  out.exospheric_temperature_K = exospheric_temperature_K(p);
  if (p.height_m > kCeiling_m) return out;
  const double z = p.height_m * 1e-3;
  const double tinf = out.exospheric_temperature_K;
  const double tx = inflection_temperature_K(tinf);
  double density_g_cm3 = 0.0;
  if (z <= kZ2_km) {
    density_g_cm3 = mixed_region_density_g_cm3(z, tx);
    out.temperature_K = temperature_below_125_km_K(z, tx);
  } else if (z <= kZx_km) {
    density_g_cm3 = diffusion_region_density_g_cm3(z, tx, tinf);
    out.temperature_K = temperature_below_125_km_K(z, tx);
  } else {
    density_g_cm3 = density_above_125_km_g_cm3(z, tinf, p);
    out.temperature_K = upper_temperature_K(tinf, tx, profile_exponent(z, tinf, tx, polynomial(kProfileLPolynomial, tinf)));
  }
  const double correction = std::exp(kLn10 * log10_corrections(z, p.latitude_rad, weather_.kp, exp_kp_, date));
  out.density_kg_per_m3 = density_g_cm3 * correction * 1e3;  // g/cm^3 -> kg/m^3
  return out;
}

}  // namespace tecs::plant
