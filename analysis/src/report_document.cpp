#include "tecs/analysis/report_document.hpp"

#include <sstream>

namespace tecs::analysis {

namespace {
//! A Markdown table cell: '|' escaped.
std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

//! HTML-escaped text, with `code` spans as <code>.
std::string html_text(const std::string& s) {
  std::string out;
  bool code = false;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '`':
        out += code ? "</code>" : "<code>";
        code = !code;
        break;
      default:
        out += c;
    }
  }
  if (code) out += "</code>";
  return out;
}

}  // namespace

Block heading(std::string t) { return {Block::Kind::heading, std::move(t), {}, {}, nullptr}; }
Block para(std::string t) { return {Block::Kind::paragraph, std::move(t), {}, {}, nullptr}; }
Block list(std::vector<std::string> items) { return {Block::Kind::list, {}, std::move(items), {}, nullptr}; }
Block table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows) {
  return {Block::Kind::table, {}, std::move(header), std::move(rows), nullptr};
}
Block figure(const Figure& f) { return {Block::Kind::figure, {}, {}, {}, &f}; }

std::string markdown(const std::string& title, const std::vector<Block>& doc) {
  std::ostringstream md;
  md << "# " << title << "\n";
  for (const Block& b : doc) {
    switch (b.kind) {
      case Block::Kind::heading:
        md << "\n## " << b.text << "\n";
        break;
      case Block::Kind::paragraph:
        md << "\n" << b.text << "\n";
        break;
      case Block::Kind::list:
        md << "\n";
        for (const auto& i : b.items) md << "- " << i << "\n";
        break;
      case Block::Kind::table: {
        md << "\n|";
        for (const auto& h : b.items) md << " " << h << " |";
        md << "\n|";
        for (std::size_t i = 0; i < b.items.size(); ++i) md << " --- |";
        md << "\n";
        for (const auto& r : b.rows) {
          md << "|";
          for (const auto& c : r) md << " " << cell(c) << " |";
          md << "\n";
        }
        break;
      }
      case Block::Kind::figure:
        md << "\n### " << b.figure->id << " (" << b.figure->png << ")\n\n![" << b.figure->id << ": " << b.figure->png << "]("
           << b.figure->png << ")\n\n"
           << b.figure->id << ": " << b.figure->caption << "\n";
        break;
    }
  }
  return md.str();
}

std::string html(const std::string& title, const std::vector<Block>& doc) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << html_text(title)
    << "</title>\n<style>\n"
       "body { font-family: sans-serif; max-width: 1500px; margin: 2em auto; padding: 0 1em; color: #222; }\n"
       "table { border-collapse: collapse; margin: 1em 0; }\n"
       "th, td { border: 1px solid #bbb; padding: 0.3em 0.6em; text-align: left; vertical-align: top; }\n"
       "th { background: #eee; }\n"
       "figure { margin: 1.5em 0; } img { max-width: 100%; border: 1px solid #ddd; }\n"
       "figcaption { margin-top: 0.4em; }\n"
       "code { background: #f4f4f4; padding: 0 0.2em; }\n"
       "</style>\n</head>\n<body>\n<h1>"
    << html_text(title) << "</h1>\n";
  for (const Block& b : doc) {
    switch (b.kind) {
      case Block::Kind::heading:
        h << "<h2>" << html_text(b.text) << "</h2>\n";
        break;
      case Block::Kind::paragraph:
        h << "<p>" << html_text(b.text) << "</p>\n";
        break;
      case Block::Kind::list:
        h << "<ul>\n";
        for (const auto& i : b.items) h << "<li>" << html_text(i) << "</li>\n";
        h << "</ul>\n";
        break;
      case Block::Kind::table:
        h << "<table>\n<tr>";
        for (const auto& c : b.items) h << "<th>" << html_text(c) << "</th>";
        h << "</tr>\n";
        for (const auto& r : b.rows) {
          h << "<tr>";
          for (const auto& c : r) h << "<td>" << html_text(c) << "</td>";
          h << "</tr>\n";
        }
        h << "</table>\n";
        break;
      case Block::Kind::figure:
        h << "<figure id=\"" << html_text(b.figure->png) << "\">\n<h3>" << html_text(b.figure->id) << " (" << html_text(b.figure->png)
          << ")</h3>\n<img src=\"" << html_text(b.figure->png) << "\" alt=\"" << html_text(b.figure->id + ": " + b.figure->png)
          << "\">\n<figcaption>" << html_text(b.figure->id + ": " + b.figure->caption) << "</figcaption>\n</figure>\n";
        break;
    }
  }
  h << "</body>\n</html>\n";
  return h.str();
}

}  // namespace tecs::analysis
