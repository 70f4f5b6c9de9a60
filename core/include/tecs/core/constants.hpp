#pragma once
// Physical constants shared by the plant and the controllers. SI units throughout.

#include <numbers>

namespace tecs::core {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDegToRad = kPi / 180.0;

// Earth (WGS-84 / EGM-96 values).
inline constexpr double kEarthMu_m3_per_s2 = 3.986004418e14;          //!< GM of the Earth [m^3/s^2]
inline constexpr double kEarthEquatorialRadius_m = 6378137.0;         //!< a of WGS-84 [m]
inline constexpr double kEarthFlattening = 1.0 / 298.257223563;       //!< f of WGS-84 [-]
inline constexpr double kEarthJ2 = 1.08262668e-3;                     //!< second zonal harmonic [-]
inline constexpr double kEarthRotationRate_rad_per_s = 7.2921150e-5;  //!< sidereal rate [rad/s]

inline constexpr double kStandardGravity_m_per_s2 = 9.80665;           //!< 1 g, used only at the edges [m/s^2]
inline constexpr double kStefanBoltzmann_W_per_m2K4 = 5.670374419e-8;  //!< sigma [W/(m^2 K^4)]

inline constexpr long long kNanosecondsPerSecond = 1'000'000'000LL;

}  // namespace tecs::core
