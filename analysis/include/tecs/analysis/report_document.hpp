#pragma once
// A tiny document model for reports, rendered as Markdown and as a self-contained HTML page
// (inline style, figures by relative <img>), so that report.md and report.html say the same.
// Used by `tecs analyze` (report.hpp) and `tecs sweep report`.

#include <string>
#include <vector>

#include "tecs/analysis/figures.hpp"

namespace tecs::analysis {

struct Block {
  enum class Kind { heading, paragraph, list, table, figure } kind;
  std::string text;                            //!< heading, paragraph
  std::vector<std::string> items;              //!< list; a table's header
  std::vector<std::vector<std::string>> rows;  //!< table
  const Figure* figure = nullptr;              //!< figure: must outlive the rendering
};

Block heading(std::string text);
Block para(std::string text);
Block list(std::vector<std::string> items);
Block table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows);
Block figure(const Figure& f);

//! Texts may hold `code` spans (backquotes): kept in Markdown, <code> in HTML.
std::string markdown(const std::string& title, const std::vector<Block>& doc);
std::string html(const std::string& title, const std::vector<Block>& doc);

}  // namespace tecs::analysis
