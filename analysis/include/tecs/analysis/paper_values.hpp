#pragma once
// The values the paper states in its text (Lorenzini, Cosmo, Vetrella, Moccia, "Dynamics and
// Control of the Tether Elevator/Crawler System", section "Numerical Results"), which the
// report puts beside a run's. Figures 4-7 themselves are not machine readable; only what the
// text says is here, with where it says it.

namespace tecs::analysis::paper {

// Station keeping ("Numerical Results / Station-Keeping").
inline constexpr double kOrbitalPeriod_s = 5615.0;          //!< "The orbital period is equal to 5615 s"
inline constexpr double kOrbitalFrequency_Hz = 1.8e-4;      //!< Fig. 4d main harmonic "f = 1.8e-4 Hz"
inline constexpr double kStationFrontSideOrder_g = 1e-8;    //!< "front and side accelerations ... of the order of 1e-8 g"
inline constexpr double kStationLongitudinalDc_g = 3.6e-7;  //!< Fig. 4c "dc component of 3.6e-7 g"
inline constexpr double kStationThermalLine_Hz = 3e-3;      //!< Fig. 4f "approximately 3e-3 Hz"
inline constexpr double kElevatorFrontOrder_g = 1e-7;       //!< Fig. 5 "front and side ... 1e-7 and 1e-8 g"
inline constexpr double kElevatorSideOrder_g = 1e-8;
inline constexpr double kElevatorLongitudinalDc_g = -3.86e-4;  //!< Fig. 5c "dc component of -3.86e-4 g" (paper's sign)
inline constexpr double kElevatorOrbitalLine_g = 1e-6;         //!< Fig. 5f line at the orbital frequency, "order of 1e-6 g"
inline constexpr double kElevatorThermalLines_g = 1e-7;        //!< Conclusions: "1e-7 g for frequencies between 1e-3 and 1e-2 Hz"
inline constexpr double kThermalBandLow_Hz = 1e-3;             //!< thermal g-jitters "from 1e-3 to 1e-2 Hz"
inline constexpr double kThermalBandHigh_Hz = 1e-2;
inline constexpr double kGLevelLow_g = 1.5e-5;  //!< elevator's range "from 1.5e-5 to 4e-3 g"
inline constexpr double kGLevelHigh_g = 4e-3;
inline constexpr double kStationRequirement_g = 1e-5;  //!< "present requirement of 1e-5 g (at all frequencies)"

// Crawling maneuver ("Numerical Results / Crawling Maneuvers").
inline constexpr double kCrawlStart_s = 1000.0;  //!< "At time t = 1000 s the elevator starts moving"
inline constexpr double kCrawlFrom_m = 1000.0;   //!< "from the initial distance of 1 km"
inline constexpr double kCrawlTo_m = 5000.0;     //!< "to the final distance of 5 km"

}  // namespace tecs::analysis::paper
