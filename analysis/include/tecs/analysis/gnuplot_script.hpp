#pragma once
// The pieces every gnuplot figure of the project is made of: its data files (whitespace-
// separated columns under a '#' header naming each column with its unit) and the start of its
// script (terminal pngcairo when the gnuplot has it, else png; the output; the common style).
// Used by the paper's figures (figures.hpp) and `tecs sweep report`.

#include <filesystem>
#include <string>
#include <vector>

namespace tecs::analysis {

//! A gnuplot string literal ("..." with " and \ escaped).
std::string gnuplot_quoted(const std::string& s);

//! The start of a script that makes `png` (width x height pixels); `made_by` names the command
//! in its first comment line.
std::string gnuplot_preamble(const std::string& made_by, const std::string& png, int width, int height);

//! Columns of equal length into a data file: "# what", one "# column N: NAME" line per column,
//! then the rows (9 significant digits). Throws RunDataError naming the path when it cannot write.
void write_data_file(const std::filesystem::path& path, const std::string& what, const std::vector<std::string>& names,
                     const std::vector<const std::vector<double>*>& columns);

}  // namespace tecs::analysis
