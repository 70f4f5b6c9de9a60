#pragma once
// The paper's figures, for gnuplot: each writes its data files (whitespace-separated columns,
// a '#' header naming each column with its unit) and a script FIG.gp into the output folder;
// running the script (gnuplot.hpp) makes FIG.png there. Terminal pngcairo when the gnuplot has
// it, else png.
//
//   Fig. 4  fig4_station.png   Station SBRF accelerations: a-c time histories (front, side,
//                              longitudinal) [g] against time [s]; d-f their amplitude spectra
//                              [g] against frequency [Hz], log-log, DC removed
//   Fig. 5  fig5_elevator.png  the same for the elevator
//   Fig. 6  fig6_crawl.png     the crawl: a) Station–elevator distance and controlled travel
//                              [km], b) controlled and actual speed [m/s], c) front and
//                              d) longitudinal acceleration of the elevator [g] against the
//                              ideal unperturbed elevator (ideal_elevator.hpp)
//   Fig. 7  fig7_station.png   Station SBRF accelerations during the crawl [g]
//
// On every spectrum: the orbital frequency Ω/2π (dotted) and the thermal g-jitter band
// 1e-3..1e-2 Hz (shaded). The Station's 1e-5 g requirement: a dashed line on its spectra; on
// its time histories ±1e-5 g dashed lines when the panel's data reach at least 1/20 of it,
// else a note in the panel's title of how far below it they stay (the lines would flatten the
// data).

#include <filesystem>
#include <string>
#include <vector>

#include "tecs/analysis/accelerations.hpp"
#include "tecs/analysis/ideal_elevator.hpp"
#include "tecs/analysis/run_data.hpp"

namespace tecs::analysis {

struct Figure {
  std::string id;                       //!< "Fig. 4"
  std::string png;                      //!< file name in the output folder, e.g. "fig4_station.png"
  std::string caption;                  //!< what it shows, panel by panel
  std::filesystem::path script;         //!< the gnuplot script that makes it
  std::vector<std::string> data_files;  //!< file names in the output folder
};

//! Fig. 4 (number 4, the Station: with the requirement) or Fig. 5 (number 5, the elevator).
Figure write_sbrf_figure(const std::filesystem::path& out_dir, int number, const std::string& scenario_name,
                         const std::vector<double>& time_s, const BodyAccelerations& body, double orbital_frequency_Hz);

//! Fig. 6: needs crawler.travel[m] and crawler.rate[m/s] (throws RunDataError naming them).
Figure write_crawl_figure(const std::filesystem::path& out_dir, const RunData& run, const BodyAccelerations& elevator,
                          const IdealElevator& ideal);

//! Fig. 7: the Station during the crawl.
Figure write_station_crawl_figure(const std::filesystem::path& out_dir, const std::string& scenario_name, const std::vector<double>& time_s,
                                  const BodyAccelerations& station);

}  // namespace tecs::analysis
