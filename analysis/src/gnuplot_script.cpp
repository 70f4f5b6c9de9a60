#include "tecs/analysis/gnuplot_script.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "tecs/analysis/run_data.hpp"

namespace tecs::analysis {

namespace fs = std::filesystem;

std::string gnuplot_quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

void write_data_file(const fs::path& path, const std::string& what, const std::vector<std::string>& names,
                     const std::vector<const std::vector<double>*>& columns) {
  std::ofstream out(path);
  if (!out) throw RunDataError("cannot write " + path.string());
  out << "# " << what << "\n";
  for (std::size_t c = 0; c < names.size(); ++c) out << "# column " << c + 1 << ": " << names[c] << "\n";
  const std::size_t n = columns.empty() ? 0 : columns.front()->size();
  char b[32];
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      std::snprintf(b, sizeof b, "%.9g", (*columns[c])[i]);
      out << (c ? " " : "") << b;
    }
    out << '\n';
  }
  if (!out) throw RunDataError("write to " + path.string() + " failed");
}

std::string gnuplot_preamble(const std::string& made_by, const std::string& png, int width, int height) {
  std::ostringstream s;
  s << "# Made by `" << made_by << "`: run `gnuplot " << fs::path(png).replace_extension(".gp").string() << "` in this folder to remake "
    << png << ".\n"
    << "set encoding utf8\n"
    << "if (strstrt(GPVAL_TERMINALS, \"pngcairo\") > 0) {\n"
    << "  set terminal pngcairo size " << width << "," << height << " enhanced font \"Sans,10\"\n"
    << "} else {\n"
    << "  set terminal png size " << width << "," << height << "\n"
    << "}\n"
    << "set output " << gnuplot_quoted(png) << "\n"
    << "set grid lc rgb \"#d0d0d0\"\n"
    << "set style textbox opaque noborder\n"
    << "set key bottom right opaque font \",9\"\n";
  return s.str();
}

}  // namespace tecs::analysis
