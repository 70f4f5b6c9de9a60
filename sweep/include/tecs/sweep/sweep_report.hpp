#pragma once
// The report of a sweep (`tecs sweep report DIR`), in OUT (default DIR/report), in the shape of
// `tecs analyze`'s: report.md and report.html from one document, the figures as gnuplot
// scripts with their data and PNGs, and report.json for scripts and tests.
//
//   pareto.png        the Station's peak acceleration [g] against the crawl time [s], every
//                     completed case, the Pareto front joined and labelled with case numbers
//   axis_N.png        per swept key N (0-based): crawl time, the Station's peak acceleration,
//                     final distance error and peak crawl speed against the key's values (a
//                     key whose values are not all numbers: one column per value, in order)

#include <filesystem>
#include <string>
#include <vector>

#include "tecs/sweep/sweep_folder.hpp"

namespace tecs::sweep {

struct SweepReportOptions {
  std::filesystem::path sweep_dir;
  std::filesystem::path out_dir;  //!< empty: sweep_dir/report
  std::string gnuplot = "gnuplot";
};

struct SweepReport {
  std::filesystem::path out_dir, report_md, report_html, report_json;
  std::vector<std::string> figures;       //!< PNG file names, in order
  std::vector<std::size_t> pareto_cases;  //!< case indices on the front, increasing crawl time
};

//! Reads DIR's results (collecting the case files again), writes the report. Throws
//! std::runtime_error naming the folder, or analysis::GnuplotError.
SweepReport write_sweep_report(const SweepReportOptions& options);

}  // namespace tecs::sweep
