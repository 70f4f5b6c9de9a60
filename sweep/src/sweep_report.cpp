#include "tecs/sweep/sweep_report.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "tecs/analysis/gnuplot.hpp"
#include "tecs/analysis/gnuplot_script.hpp"
#include "tecs/analysis/report_document.hpp"
#include "tecs/sweep/pareto.hpp"

namespace tecs::sweep {

namespace fs = std::filesystem;
using analysis::gnuplot_quoted;

namespace {
constexpr const char* kMadeBy = "tecs sweep report";

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

std::optional<double> as_number(const std::string& s) {
  double x = 0.0;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (error != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return x;
}

//! The figures of merit plotted against each axis: result member, label with unit.
struct Output {
  std::optional<double> CaseResult::*member;
  const char* label;
};
const std::vector<Output>& outputs() {
  static const std::vector<Output> o = {{&CaseResult::crawl_time_s, "crawl time [s]"},
                                        {&CaseResult::station_peak_g, "Station peak |a| [g]"},
                                        {&CaseResult::final_distance_error_m, "final distance error [m]"},
                                        {&CaseResult::peak_crawl_speed_m_per_s, "peak crawl speed [m/s]"}};
  return o;
}

//! An axis's x values per case: its numbers, or the position of its value among the distinct
//! values (in order of first appearance) when not all are numbers.
struct AxisScale {
  std::vector<std::string> categories;  //!< empty: numeric
  std::map<std::string, double> position;
  bool log = false;  //!< positive numbers spanning more than a decade
  double x(const std::string& value) const { return categories.empty() ? *as_number(value) : position.at(value); }
};

AxisScale axis_scale(const Collected& c, std::size_t axis) {
  AxisScale s;
  bool numeric = true;
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (const CaseResult& r : c.cases) {
    if (axis >= r.settings.size()) continue;
    const std::string& v = r.settings[axis].value;
    if (!s.position.count(v)) {
      s.position[v] = static_cast<double>(s.categories.size());
      s.categories.push_back(v);
    }
    const auto x = as_number(v);
    numeric = numeric && x.has_value();
    if (x) lo = std::min(lo, *x), hi = std::max(hi, *x);
  }
  if (numeric) {
    s.categories.clear();
    s.log = lo > 0.0 && hi / lo > 10.0;
  }
  return s;
}

//! The completed cases of one series (the same values of every other axis), in increasing x.
struct Series {
  std::string label;  //!< "maneuver.gamma = 4", "" when the cases are not split
  std::vector<std::vector<double>> columns = std::vector<std::vector<double>>(2 + outputs().size());
};

//! Splits the completed cases by the values of the other axes when that gives 2 to 8 series
//! (one line each), else one series of points.
std::vector<Series> axis_series(const Collected& c, std::size_t axis, const AxisScale& scale) {
  std::map<std::string, std::vector<const CaseResult*>> by_label;
  std::vector<std::string> order;
  for (const CaseResult& r : c.cases) {
    if (!r.completed() || axis >= r.settings.size()) continue;
    std::string label;
    for (std::size_t k = 0; k < r.settings.size(); ++k) {
      if (k != axis) label += (label.empty() ? "" : ", ") + r.settings[k].key + " = " + r.settings[k].value;
    }
    if (!by_label.count(label)) order.push_back(label);
    by_label[label].push_back(&r);
  }
  const bool split = order.size() >= 2 && order.size() <= 8;
  std::vector<Series> series(split ? order.size() : 1);
  for (std::size_t i = 0; i < order.size(); ++i) {
    Series& s = series[split ? i : 0];
    if (split) s.label = order[i];
    for (const CaseResult* r : by_label[order[i]]) {
      s.columns[0].push_back(scale.x(r->settings[axis].value));
      s.columns[1].push_back(static_cast<double>(r->index));
      for (std::size_t o = 0; o < outputs().size(); ++o) {
        const auto& v = r->*(outputs()[o].member);
        s.columns[2 + o].push_back(v ? *v : std::nan(""));
      }
    }
  }
  for (Series& s : series) {  // in increasing x, so that a series' line runs along the axis
    std::vector<std::size_t> idx(s.columns[0].size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return s.columns[0][a] < s.columns[0][b]; });
    for (auto& col : s.columns) {
      std::vector<double> sorted;
      sorted.reserve(idx.size());
      for (std::size_t i : idx) sorted.push_back(col[i]);
      col = sorted;
    }
  }
  return series;
}

analysis::Figure axis_figure(const SweepReportOptions& opt, const fs::path& out, const Collected& c, std::size_t axis) {
  const AxisScale scale = axis_scale(c, axis);
  const std::string key = c.keys[axis];
  const std::string stem = "axis_" + std::to_string(axis);
  const std::vector<Series> series = axis_series(c, axis, scale);
  std::vector<std::string> names = {scale.categories.empty() ? key : key + " (value number)", "case"};
  for (const Output& o : outputs()) names.emplace_back(o.label);
  std::vector<std::string> files;
  for (std::size_t i = 0; i < series.size(); ++i) {
    files.push_back(series.size() == 1 ? stem + ".dat" : stem + "_series" + std::to_string(i) + ".dat");
    std::vector<const std::vector<double>*> cols;
    for (const auto& col : series[i].columns) cols.push_back(&col);
    analysis::write_data_file(out / files.back(),
                              "sweep " + key + ": completed cases" + (series[i].label.empty() ? "" : " with " + series[i].label), names,
                              cols);
  }
  std::ostringstream s;
  s << analysis::gnuplot_preamble(kMadeBy, stem + ".png", 1400, 1000) << "set termoption noenhanced\nset multiplot layout 2,2 title "
    << gnuplot_quoted("Sweep: figures of merit against " + key) << "\nset xlabel " << gnuplot_quoted(key)
    << "\nset format y \"%.3g\"\nset key below font \",8\"\nset offsets graph 0.03, graph 0.03, graph 0.05, graph 0.05\n";
  if (scale.log) s << "set logscale x\n";
  if (!scale.categories.empty()) {
    s << "set xrange [-0.5:" << static_cast<double>(scale.categories.size()) - 0.5 << "]\nset xtics (";
    for (std::size_t i = 0; i < scale.categories.size(); ++i) s << (i ? ", " : "") << gnuplot_quoted(scale.categories[i]) << " " << i;
    s << ")\n";
  }
  for (std::size_t o = 0; o < outputs().size(); ++o) {
    s << "set title " << gnuplot_quoted(outputs()[o].label) << "\nset ylabel " << gnuplot_quoted(outputs()[o].label) << "\nplot ";
    for (std::size_t i = 0; i < series.size(); ++i) {
      s << (i ? ", " : "") << gnuplot_quoted(files[i]) << " using 1:" << 3 + o
        << (series.size() == 1 ? " with points pt 7 ps 1.2 lc rgb \"#1f4e9a\" notitle"
                               : " with linespoints pt 7 ps 1.2 lw 1.5 title " + gnuplot_quoted(series[i].label));
    }
    s << "\n";
  }
  s << "unset multiplot\n";
  const fs::path script = out / (stem + ".gp");
  write_file_atomically(script, s.str());
  analysis::plot_figure(opt.gnuplot, script, out / (stem + ".png"));
  return {"Sweep figure " + std::to_string(axis + 1), stem + ".png",
          "crawl time, the Station's peak |a|, final distance error and peak crawl speed against " + key +
              (series.size() > 1 ? ", one line per value of the other keys" : "") + " (every completed case; data " + files.front() +
              (files.size() > 1 ? " ..." : "") + ")",
          script, files};
}

analysis::Figure pareto_figure(const SweepReportOptions& opt, const fs::path& out, const Collected& c,
                               const std::vector<const CaseResult*>& front) {
  std::vector<double> x, y, index, fx, fy, findex;
  for (const CaseResult& r : c.cases) {
    if (!r.completed() || !r.crawl_time_s || !r.station_peak_g) continue;
    x.push_back(*r.crawl_time_s), y.push_back(*r.station_peak_g), index.push_back(static_cast<double>(r.index));
  }
  for (const CaseResult* r : front) {
    fx.push_back(*r->crawl_time_s), fy.push_back(*r->station_peak_g), findex.push_back(static_cast<double>(r->index));
  }
  analysis::write_data_file(out / "pareto_cases.dat", "every completed case", {"crawl time [s]", "Station peak |a| [g]", "case"},
                            {&x, &y, &index});
  analysis::write_data_file(out / "pareto_front.dat", "the Pareto front, increasing crawl time",
                            {"crawl time [s]", "Station peak |a| [g]", "case"}, {&fx, &fy, &findex});
  std::ostringstream s;
  s << analysis::gnuplot_preamble(kMadeBy, "pareto.png", 1100, 750)
    << "set title \"Crawl time against the Station's peak acceleration: the Pareto front\"\n"
    << "set termoption noenhanced\nset xlabel \"crawl time [s]\"\nset ylabel \"Station peak |a| [g]\"\nset format y \"%.2e\"\nset key top "
       "right\n"
    << "plot \"pareto_cases.dat\" using 1:2 with points pt 7 ps 1.1 lc rgb \"#9aa9c8\" title \"cases\", "
    << "\"pareto_front.dat\" using 1:2 with linespoints pt 7 ps 1.4 lw 2 lc rgb \"#d95f02\" title \"Pareto front\", "
    << "\"pareto_front.dat\" using 1:2:(sprintf(\"%d\", $3)) with labels offset 1.2,0.8 font \",9\" notitle\n";
  write_file_atomically(out / "pareto.gp", s.str());
  analysis::plot_figure(opt.gnuplot, out / "pareto.gp", out / "pareto.png");
  return {"Sweep figure 0",
          "pareto.png",
          "the Station's peak |a| against the crawl time for every completed case (grey), the Pareto front joined (orange) "
          "and labelled with its case numbers",
          out / "pareto.gp",
          {"pareto_cases.dat", "pareto_front.dat"}};
}

std::vector<std::string> inputs_of(const CaseResult& r) {
  std::vector<std::string> v;
  for (const Setting& s : r.settings) v.push_back(s.value);
  return v;
}

std::vector<analysis::Block> document(const nlohmann::json& sweep, const Collected& c, const std::vector<const CaseResult*>& front,
                                      const std::vector<analysis::Figure>& figures) {
  using namespace analysis;
  std::vector<Block> doc;
  doc.push_back(heading("Sweep"));
  doc.push_back(list({"sweep file: `" + sweep.value("sweep_file", std::string("?")) + "`",
                      "base scenario: `" + sweep.value("base_scenario", std::string("?")) + "`",
                      "mode: " + sweep.value("mode", std::string("?")) +
                          (sweep.contains("seed") ? ", seed " + std::to_string(sweep.at("seed").get<std::uint64_t>()) : ""),
                      std::to_string(c.cases.size()) + " cases: " + std::to_string(c.completed) + " completed, " +
                          std::to_string(c.not_completed) + " failed or refused, " + std::to_string(c.missing) + " missing"}));
  doc.push_back(
      para("Figures of merit (docs/sweeps.md): the crawl time is from the first sample with the crawler's rate above "
           "0.1 % of its peak to the last above 1 % (as `tecs analyze`); the Station's peak |a| is the largest "
           "magnitude of its accelerometer reading over the run; the final distance error is the Station–elevator "
           "distance at the end less the maneuver's target."));
  std::vector<std::string> header = {"case"};
  for (const auto& k : c.keys) header.push_back(k);
  for (const char* h : {"crawl time [s]", "Station peak |a| [g]", "final distance error [m]", "peak crawl speed [m/s]"})
    header.emplace_back(h);
  std::vector<std::vector<std::string>> rows;
  for (const CaseResult* r : front) {
    std::vector<std::string> row = {std::to_string(r->index)};
    for (auto& v : inputs_of(*r)) row.push_back(v);
    for (const Output& o : outputs()) row.push_back(r->*(o.member) ? num(*(r->*(o.member))) : "");
    rows.push_back(row);
  }
  std::string unended;
  for (const CaseResult& r : c.cases) {
    if (r.completed() && !r.crawl_ended) unended += (unended.empty() ? "" : ", ") + std::to_string(r.index);
  }
  if (!unended.empty()) {
    doc.push_back(para("The run ends before the crawl does in cases " + unended +
                       ": their crawl time is the run's, not the crawl's (lengthen simulation.duration_s)."));
  }
  doc.push_back(heading("Pareto front: crawl time against the Station's peak acceleration"));
  doc.push_back(para(std::to_string(front.size()) + " of the " + std::to_string(c.completed) +
                     " completed cases are on the front (no other case is faster without a larger Station peak):"));
  doc.push_back(table(header, rows));
  std::vector<std::vector<std::string>> failed;
  for (const CaseResult& r : c.cases) {
    if (r.completed()) continue;
    std::vector<std::string> row = {std::to_string(r.index)};
    for (std::size_t k = 0; k < c.keys.size(); ++k) row.push_back(k < r.settings.size() ? r.settings[k].value : "");
    row.push_back(r.status);
    failed.push_back(row);
  }
  if (!failed.empty()) {
    std::vector<std::string> h = {"case"};
    for (const auto& k : c.keys) h.push_back(k);
    h.emplace_back("status");
    doc.push_back(heading("Cases not completed"));
    doc.push_back(table(h, failed));
  }
  doc.push_back(heading("Figures"));
  for (const Figure& f : figures) doc.push_back(figure(f));
  return doc;
}
}  // namespace

SweepReport write_sweep_report(const SweepReportOptions& opt) {
  SweepReport report;
  const Collected c = read_results(opt.sweep_dir);
  const nlohmann::json sweep = SweepFolder(opt.sweep_dir).read_description();
  report.out_dir = opt.out_dir.empty() ? opt.sweep_dir / "report" : opt.out_dir;
  std::error_code ec;
  fs::create_directories(report.out_dir, ec);
  if (ec) throw std::runtime_error("cannot create " + report.out_dir.string() + ": " + ec.message());

  std::vector<const CaseResult*> candidates;
  std::vector<FigurePair> points;
  for (const CaseResult& r : c.cases) {
    if (!r.completed() || !r.crawl_time_s || !r.station_peak_g) continue;
    candidates.push_back(&r);
    points.push_back({*r.crawl_time_s, *r.station_peak_g});
  }
  std::vector<const CaseResult*> front;
  for (std::size_t i : pareto_front(points)) {
    front.push_back(candidates[i]);
    report.pareto_cases.push_back(candidates[i]->index);
  }
  std::vector<analysis::Figure> figures;
  if (!candidates.empty()) {
    figures.push_back(pareto_figure(opt, report.out_dir, c, front));
    for (std::size_t a = 0; a < c.keys.size(); ++a) figures.push_back(axis_figure(opt, report.out_dir, c, a));
  }
  for (const auto& f : figures) report.figures.push_back(f.png);

  const std::string title = "Sweep " + sweep.value("name", std::string("?"));
  const auto doc = document(sweep, c, front, figures);
  report.report_md = report.out_dir / "report.md";
  report.report_html = report.out_dir / "report.html";
  report.report_json = report.out_dir / "report.json";
  write_file_atomically(report.report_md, analysis::markdown(title, doc));
  write_file_atomically(report.report_html, analysis::html(title, doc));
  nlohmann::json j;
  j["sweep"] = sweep;
  j["completed"] = c.completed;
  j["not_completed"] = c.not_completed;
  j["missing"] = c.missing;
  j["pareto_front"] = report.pareto_cases;
  j["figures"] = report.figures;
  write_file_atomically(report.report_json, j.dump(2) + "\n");
  return report;
}

}  // namespace tecs::sweep
