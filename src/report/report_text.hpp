#pragma once
// The pieces every run report (report/run_report.hpp) is assembled from: numbers printed
// one way (%.6g, so a report reads the same bytes whenever its JSON does), Markdown
// tables, code blocks, and the figures a report section asks for.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace smctune {

/// %.6g of a double; "-" for a JSON null, the text of a string, true/false for booleans.
std::string report_number(double value);
std::string report_value(const nlohmann::json& value);
/// 100 x, %.3g, with a sign and " %": a relative change.
std::string report_percent(double fraction);

/// A GitHub-flavoured Markdown table (cells escaped for '|' and newlines).
std::string markdown_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);

/// A fenced code block of `text` (a fence longer than any backtick run inside).
std::string markdown_code_block(const std::string& text, const std::string& language);

/// One figure of a report: data files and a gnuplot script (report/gnuplot.hpp) drawing
/// <stem>.png and <stem>.svg, all under DIR/report/.
struct ReportFigure {
  std::string stem;
  std::string script;
  std::vector<std::pair<std::string, std::string>> data;  // file name, content
};

/// A section's Markdown and the figures it refers to (as report/<stem>.png).
struct ReportSection {
  std::string markdown;
  std::vector<ReportFigure> figures;
};

}  // namespace smctune
