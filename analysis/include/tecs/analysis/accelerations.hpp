#pragma once
// The accelerometer readings of one body in SBRF (front, side, longitudinal: the columns
// BODY.sf_front/sf_side/sf_long[m/s^2] of a run, docs/physics.md "Accelerometer model"), in g
// (9.80665 m/s^2), as time histories, with their DC-removed amplitude spectra (spectrum.hpp)
// and DC values. The paper's Figs. 4 (Station), 5 (elevator) and 7.

#include <array>
#include <string>
#include <vector>

#include "tecs/analysis/run_data.hpp"
#include "tecs/analysis/spectrum.hpp"

namespace tecs::analysis {

//! SBRF axes in column-name order: front (x_SB), side (y_SB), longitudinal (z_SB, to the Earth).
inline constexpr std::array<const char*, 3> kSbrfAxes = {"front", "side", "long"};
inline constexpr std::array<const char*, 3> kSbrfAxisNames = {"front", "side", "longitudinal"};

struct ComponentAnalysis {
  std::string column;          //!< the run's column, e.g. "station.sf_front[m/s^2]"
  std::vector<double> g;       //!< the time history [g]
  AmplitudeSpectrum spectrum;  //!< of g, DC removed; spectrum.dc is the DC [g]
  double min_g = 0.0, max_g = 0.0;
  double peak_fluctuation_g = 0.0;  //!< max |g − DC|: the fluctuation's amplitude [g]
};

struct BodyAccelerations {
  std::string body;
  std::array<ComponentAnalysis, 3> axes;  //!< front, side, longitudinal
  double max_magnitude_g = 0.0;           //!< max over the run of |(front, side, long)| [g]
  double max_magnitude_time_s = 0.0;      //!< when [s]
};

//! Reads BODY.sf_{front,side,long}[m/s^2] of the run and analyses them. Throws RunDataError
//! naming the file and the missing column.
BodyAccelerations body_accelerations(const RunData& run, const std::string& body);

}  // namespace tecs::analysis
