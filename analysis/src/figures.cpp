#include "tecs/analysis/figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "tecs/analysis/gnuplot_script.hpp"
#include "tecs/analysis/paper_values.hpp"

namespace tecs::analysis {

namespace fs = std::filesystem;

namespace {
constexpr const char* kMeasured = "#1f4e9a";
constexpr const char* kIdeal = "#d95f02";
constexpr const char* kIdealCrawl = "#7570b3";
constexpr const char* kRequirement = "#c0142b";

std::string fmt(const char* format, double v) {
  char b[64];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

double max_abs(const std::vector<double>& x) {
  double m = 0.0;
  for (double v : x) m = std::max(m, std::abs(v));
  return m;
}

//! The y format of a time-history panel: enough digits to tell its tics apart ("%.Ne",
//! N from the data's magnitude over a fifth of their range, 1..6).
std::string y_format(const std::vector<double>& g) {
  const auto [lo, hi] = std::minmax_element(g.begin(), g.end());
  const double magnitude = std::max(std::abs(*lo), std::abs(*hi));
  const double step = (*hi - *lo) / 5.0;
  int digits = 1;
  if (step > 0.0 && magnitude > 0.0) digits = std::clamp(static_cast<int>(std::ceil(std::log10(magnitude / step))), 1, 6);
  return "%." + std::to_string(digits) + "e";
}

//! A time-history panel: its settings, then its plot.
struct TimePanel {
  std::string before;      //!< commands before the plot
  std::string items;       //!< plot items after the data
  std::string title_note;  //!< appended to the panel's title
};

//! The Station's ±1e-5 g requirement on a time-history panel: dashed lines (and a y range
//! that shows them) when the data reach 1/20 of it, else a note of the margin.
TimePanel requirement_on_time_panel(const std::vector<double>& g) {
  const double req = paper::kStationRequirement_g;
  const double peak = max_abs(g);
  if (peak >= req / 20.0) {
    const double y = 1.6 * std::max(req, peak);
    return {"set yrange [" + fmt("%g", -y) + ":" + fmt("%g", y) + "]\n",
            ", " + fmt("%g", req) + " with lines dt 2 lw 1.5 lc rgb \"" + kRequirement + "\" title \"Station requirement ±10^{-5} g\", " +
                fmt("%g", -req) + " with lines dt 2 lw 1.5 lc rgb \"" + kRequirement + "\" notitle",
            ""};
  }
  return {"", "", "  (requirement 10^{-5} g: " + fmt("%.0f", req / std::max(peak, 1e-300)) + " × the largest |value|, off scale)"};
}

std::string time_panel(const std::string& title, const std::string& ylabel, const std::vector<double>& g, const std::string& plot) {
  return "set title " + gnuplot_quoted(title) + "\nset xlabel \"time [s]\"\nset ylabel " + gnuplot_quoted(ylabel) + "\nset format y " +
         gnuplot_quoted(y_format(g)) + "\nplot " + plot + "\nset yrange [*:*]\n";
}
}  // namespace

Figure write_sbrf_figure(const fs::path& out_dir, int number, const std::string& scenario_name, const std::vector<double>& time_s,
                         const BodyAccelerations& body, double orbital_frequency_Hz) {
  const bool station = number == 4;
  const std::string who = station ? "Space Station" : "elevator";
  const std::string stem = "fig" + std::to_string(number) + "_" + (station ? "station" : "elevator");
  Figure f;
  f.id = "Fig. " + std::to_string(number);
  f.png = stem + ".png";
  f.script = out_dir / (stem + ".gp");
  f.caption = who +
              " acceleration components in SBRF [g]: a) front, b) side, c) longitudinal against time; their "
              "amplitude spectra with the DC removed (Hann window, amplitude scaling 2/Σw, log-log): d) front, e) side, "
              "f) longitudinal." +
              std::string(station ? " Dashed: the Station's 10^-5 g requirement." : "");
  const std::string time_file = stem + "_time.dat";
  const std::string spectrum_file = stem + "_spectrum.dat";
  f.data_files = {time_file, spectrum_file};
  write_data_file(out_dir / time_file, who + " SBRF accelerations, run " + scenario_name,
                  {"time [s]", "front [g]", "side [g]", "longitudinal [g]"}, {&time_s, &body.axes[0].g, &body.axes[1].g, &body.axes[2].g});
  const auto& s0 = body.axes[0].spectrum;
  write_data_file(out_dir / spectrum_file,
                  who + " amplitude spectra, DC removed, Hann window, scaling 2/sum(w); bin width " + fmt("%.6g", s0.bin_width_Hz) +
                      " Hz, " + std::to_string(s0.samples) + " samples, FFT length " + std::to_string(s0.fft_length),
                  {"frequency [Hz]", "front amplitude [g]", "side amplitude [g]", "longitudinal amplitude [g]"},
                  {&s0.frequency_Hz, &body.axes[0].spectrum.amplitude, &body.axes[1].spectrum.amplitude, &body.axes[2].spectrum.amplitude});

  std::ostringstream gp;
  gp << gnuplot_preamble("tecs analyze", f.png, 1400, 1200) << "set multiplot layout 3,2 columnsfirst title "
     << gnuplot_quoted(f.id + "  " + who + " acceleration components (SBRF), run " + scenario_name) << " noenhanced\n";
  const char* letters_time[3] = {"a", "b", "c"};
  const char* letters_spectrum[3] = {"d", "e", "f"};
  for (std::size_t a = 0; a < 3; ++a) {
    std::string plot = gnuplot_quoted(time_file) + " using 1:" + std::to_string(a + 2) + " with lines lc rgb \"" + kMeasured + "\" notitle";
    TimePanel panel;
    if (station) panel = requirement_on_time_panel(body.axes[a].g);
    gp << panel.before
       << time_panel(std::string(letters_time[a]) + ") " + kSbrfAxisNames[a] + panel.title_note, std::string(kSbrfAxisNames[a]) + " [g]",
                     body.axes[a].g, plot + panel.items);
  }
  const double f_lo = s0.frequency_Hz.front(), f_hi = s0.frequency_Hz.back();
  gp << "set logscale xy\nset xrange [" << fmt("%.9g", f_lo) << ":" << fmt("%.9g", f_hi) << "]\n"
     << "set format x \"10^{%L}\"\nset format y \"10^{%L}\"\nset xlabel \"frequency [Hz]\"\n"
     << "set object 1 rect from first " << paper::kThermalBandLow_Hz << ", graph 0 to first " << paper::kThermalBandHigh_Hz
     << ", graph 1 fillcolor rgb \"#ececec\" fillstyle solid 1.0 noborder behind\n"
     << "set label 2 \"thermal band\" at first " << paper::kThermalBandLow_Hz * 1.1 << ", graph 0.05 font \",8\"\n"
     << "set arrow 1 from first " << fmt("%.9g", orbital_frequency_Hz) << ", graph 0 to first " << fmt("%.9g", orbital_frequency_Hz)
     << ", graph 1 nohead dt 3 lc rgb \"#555555\"\n"
     << "set label 1 \"Ω/2π\" at first " << fmt("%.9g", orbital_frequency_Hz)
     << ", graph 0.94 offset 0.5,0 font \",9\"\nset key bottom left\n";
  for (std::size_t a = 0; a < 3; ++a) {
    // Room above the highest of the data and the requirement, so a line at the top shows.
    const auto& amp = body.axes[a].spectrum.amplitude;
    const double top = std::max(station ? paper::kStationRequirement_g : 0.0, *std::max_element(amp.begin(), amp.end()));
    gp << "set yrange [*:" << fmt("%.3g", 10.0 * top) << "]\n";
    std::string plot = gnuplot_quoted(spectrum_file) + " using 1:" + std::to_string(a + 2) + " with lines lc rgb \"" + kMeasured +
                       "\" title \"" + kSbrfAxisNames[a] + "\"";
    if (station) {
      plot += ", " + fmt("%g", paper::kStationRequirement_g) + " with lines dt 2 lw 1.5 lc rgb \"" + kRequirement +
              "\" title \"Station requirement 10^{-5} g\"";
    }
    gp << "set title " << gnuplot_quoted(std::string(letters_spectrum[a]) + ") " + kSbrfAxisNames[a] + " spectrum (DC removed)")
       << "\nset ylabel " << gnuplot_quoted(std::string(kSbrfAxisNames[a]) + " amplitude [g]") << "\nplot " << plot << "\n";
  }
  gp << "unset multiplot\n";
  std::ofstream(f.script) << gp.str();
  return f;
}

Figure write_crawl_figure(const fs::path& out_dir, const RunData& run, const BodyAccelerations& elevator, const IdealElevator& ideal) {
  Figure f;
  f.id = "Fig. 6";
  f.png = "fig6_crawl.png";
  f.script = out_dir / "fig6_crawl.gp";
  f.caption =
      "The elevator during the crawl: a) distance from the Station (actual) and the controlled travel along "
      "the tether; b) speed, controlled and actual; c) front and d) longitudinal acceleration [g], measured "
      "against the ideal unperturbed elevator (front 2Ωḋ; longitudinal 3Ω²d, and 3Ω²d − d̈ with the crawl's own "
      "acceleration; d the distance from the orbital centre).";
  const std::string data = "fig6_crawl.dat";
  f.data_files = {data};
  const auto& travel = run.column("crawler.travel", "m");
  const auto& rate = run.column("crawler.rate", "m/s");
  const std::size_t n = run.rows();
  std::vector<double> distance_km(n), travel_km(n);
  for (std::size_t i = 0; i < n; ++i) {
    distance_km[i] = ideal.distance_from_station_m[i] / 1e3;
    travel_km[i] = travel[i] / 1e3;
  }
  const std::vector<double> actual_speed = derivative(ideal.distance_from_station_m, run.sample_interval_s());
  write_data_file(
      out_dir / data, "the elevator during the crawl, run " + run.scenario_name,
      {"time [s]", "distance from the Station [km]", "controlled travel crawler.travel [km]", "controlled speed crawler.rate [m/s]",
       "actual speed d(distance)/dt [m/s]", "front, measured [g]", "front, ideal 2*Omega*d' [g]", "longitudinal, measured [g]",
       "longitudinal, ideal 3*Omega^2*d [g]", "longitudinal, ideal 3*Omega^2*d - d'' [g]"},
      {&run.time_s(), &distance_km, &travel_km, &rate, &actual_speed, &elevator.axes[0].g, &ideal.front_g, &elevator.axes[2].g,
       &ideal.long_g, &ideal.long_with_crawl_g});
  const std::string q = gnuplot_quoted(data);
  const std::string measured = std::string(" with lines lw 1.5 lc rgb \"") + kMeasured + "\"";
  const std::string ideal_style = std::string(" with lines lw 1.5 dt 2 lc rgb \"") + kIdeal + "\"";
  std::ostringstream gp;
  gp << gnuplot_preamble("tecs analyze", f.png, 1400, 1000) << "set multiplot layout 2,2 title "
     << gnuplot_quoted(f.id + "  elevator during the crawl, run " + run.scenario_name) << " noenhanced\n"
     << "set xlabel \"time [s]\"\nset key top left\n"
     << "set title \"a) distance\"\nset ylabel \"distance [km]\"\nset format y \"%g\"\n"
     << "plot " << q << " using 1:2" << measured << " title \"actual distance from the Station\", " << q << " using 1:3" << ideal_style
     << " title \"controlled travel Δℓ_c\"\n"
     << "set title \"b) speed\"\nset ylabel \"speed [m/s]\"\nset key center center\n"
     << "plot " << q << " using 1:4" << ideal_style << " title \"controlled (crawler rate)\", " << q << " using 1:5" << measured
     << " title \"actual (d distance/dt)\"\n"
     << "set title \"c) front acceleration\"\nset ylabel \"front [g]\"\nset format y \"%.1e\"\nset key center center\n"
     << "plot " << q << " using 1:6" << measured << " title \"measured\", " << q << " using 1:7" << ideal_style << " title \"ideal 2Ωd'\"\n"
     << "set title \"d) longitudinal acceleration\"\nset ylabel \"longitudinal [g]\"\nset key bottom right\n"
     << "plot " << q << " using 1:8" << measured << " title \"measured\", " << q << " using 1:9" << ideal_style
     << " title \"ideal 3Ω^2d\", " << q << " using 1:10 with lines lw 1 dt 4 lc rgb \"" << kIdealCrawl << "\" title \"ideal 3Ω^2d − d''\"\n"
     << "unset multiplot\n";
  std::ofstream(f.script) << gp.str();
  return f;
}

Figure write_station_crawl_figure(const fs::path& out_dir, const std::string& scenario_name, const std::vector<double>& time_s,
                                  const BodyAccelerations& station) {
  Figure f;
  f.id = "Fig. 7";
  f.png = "fig7_station.png";
  f.script = out_dir / "fig7_station.gp";
  f.caption =
      "Space Station acceleration components in SBRF during the crawl [g]: a) front, b) side, c) longitudinal, "
      "with the 10^-5 g requirement.";
  const std::string data = "fig7_station.dat";
  f.data_files = {data};
  write_data_file(out_dir / data, "Space Station SBRF accelerations during the crawl, run " + scenario_name,
                  {"time [s]", "front [g]", "side [g]", "longitudinal [g]"},
                  {&time_s, &station.axes[0].g, &station.axes[1].g, &station.axes[2].g});
  std::ostringstream gp;
  gp << gnuplot_preamble("tecs analyze", f.png, 1100, 1100) << "set multiplot layout 3,1 title "
     << gnuplot_quoted(f.id + "  Space Station acceleration components (SBRF) during the crawl, run " + scenario_name) << " noenhanced\n";
  const char* letters[3] = {"a", "b", "c"};
  for (std::size_t a = 0; a < 3; ++a) {
    const TimePanel panel = requirement_on_time_panel(station.axes[a].g);
    gp << panel.before
       << time_panel(std::string(letters[a]) + ") " + kSbrfAxisNames[a] + panel.title_note, std::string(kSbrfAxisNames[a]) + " [g]",
                     station.axes[a].g,
                     gnuplot_quoted(data) + " using 1:" + std::to_string(a + 2) + " with lines lc rgb \"" + kMeasured + "\" notitle" +
                         panel.items);
  }
  gp << "unset multiplot\n";
  std::ofstream(f.script) << gp.str();
  return f;
}

}  // namespace tecs::analysis
