#pragma once
// Calendar time of the environment models (the Sun, the Earth's rotation, the seasonal terms
// of the atmosphere). Times are UTC Julian dates; the difference UT1 - UTC (< 0.9 s) and
// TT - UTC (~69 s) are below what these models resolve (the Sun moves 0.0008 deg in 69 s),
// so one time scale serves all of them.
//
// Julian date of a Gregorian calendar date (Meeus, "Astronomical Algorithms", Ch. 7):
//   (Y, M) -> (Y - 1, M + 12) when M <= 2;  A = floor(Y/100);  B = 2 - A + floor(A/4)
//   JD = floor(365.25 (Y + 4716)) + floor(30.6001 (M + 1)) + D + B - 1524.5

#include <string>

namespace tecs::plant {

inline constexpr double kJulianDateJ2000 = 2451545.0;  //!< 2000-01-01T12:00:00 [JD]
inline constexpr double kJulianDate1958 = 2436204.5;   //!< 1958-01-01T00:00:00 [JD], origin of Jacchia's seasonal terms
inline constexpr double kSecondsPerDay = 86400.0;      //!< [s/day]

//! Julian date [days] of a Gregorian UTC date and time (day of month 1-based, fractional seconds allowed).
double julian_date(int year, int month, int day, int hour, int minute, double second);

//! Julian date [days] of "YYYY-MM-DDThh:mm:ssZ" (the scenario's orbit.epoch_utc, already checked
//! by the loader); throws std::invalid_argument naming the text when it is not of that form.
double julian_date_from_iso8601(const std::string& utc);

}  // namespace tecs::plant
