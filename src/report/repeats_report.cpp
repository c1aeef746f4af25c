#include "report/repeats_report.hpp"

#include <algorithm>

#include "report/atomic_file.hpp"
#include "report/report_text.hpp"
#include "util/number_text.hpp"
#include "util/study_error.hpp"

namespace smctune {
namespace {

nlohmann::json interval_json(const MeanInterval& m) {
  return {{"repeats", m.repeats},
          {"mean", m.mean},
          {"standard_deviation", m.standard_deviation},
          {"lower_95", m.lower},
          {"upper_95", m.upper},
          {"spread_known", m.spread_known}};
}

}  // namespace

nlohmann::json repeats_json(const RepeatSummary& summary) {
  nlohmann::json series = nlohmann::json::array();
  for (const RepeatSeries& s : summary.series) {
    nlohmann::json runs = nlohmann::json::array();
    for (const RepeatRun& r : s.runs)
      runs.push_back({{"search_seed", r.search_seed}, {"folder", r.folder}, {"status", r.status}, {"value", r.value}});
    series.push_back({{"group", s.group}, {"method", s.method}, {"runs", runs},
                      {"interval", interval_json(s.interval)}});
  }
  nlohmann::json comparisons = nlohmann::json::array();
  for (const RepeatComparison& c : summary.comparisons)
    comparisons.push_back({{"group", summary.series[c.a].group},
                           {"a", summary.series[c.a].method},
                           {"b", summary.series[c.b].method},
                           {"a_against_b", std::string(to_string(c.order))}});
  return {{"verb", summary.verb},
          {"measure", summary.measure},
          {"better", summary.higher_is_better ? "higher" : "lower"},
          {"scenario_seed", summary.scenario_seed},
          {"interval", "95 % Student t interval of the mean over the repeats; methods differ only where intervals separate"},
          {"series", series},
          {"comparisons", comparisons}};
}

void write_repeats(const std::filesystem::path& directory, const RepeatSummary& summary) {
  std::string csv = "group,method,search_seed,folder,status,value\n";
  for (const RepeatSeries& s : summary.series)
    for (const RepeatRun& r : s.runs)
      csv += s.group + "," + s.method + "," + std::to_string(r.search_seed) + "," + r.folder + "," + r.status + "," +
             number_text(r.value) + "\n";  // identifiers and folder names of our own: no quoting needed
  write_file_atomic(directory / "repeats.csv", csv);
  write_file_atomic(directory / "repeats.json", repeats_json(summary).dump(2) + "\n");
}

std::string repeats_section(const nlohmann::json& doc, const std::filesystem::path& file) {
  try {
    const std::string measure = doc.at("measure").get<std::string>();
    const bool higher = doc.at("better").get<std::string>() == "higher";
    std::size_t repeats = 0;
    std::vector<std::vector<std::string>> rows;
    for (const auto& s : doc.at("series")) {
      const auto& m = s.at("interval");
      repeats = std::max(repeats, m.at("repeats").get<std::size_t>());
      std::string seeds;
      for (const auto& r : s.at("runs")) seeds += (seeds.empty() ? "" : " ") + std::to_string(r.at("search_seed").get<std::uint64_t>());
      rows.push_back({s.at("group").get<std::string>(), s.at("method").get<std::string>(),
                      std::to_string(m.at("repeats").get<std::size_t>()), report_number(m.at("mean").get<double>()),
                      report_number(m.at("standard_deviation").get<double>()),
                      m.at("spread_known").get<bool>() ? "[" + report_number(m.at("lower_95").get<double>()) + ", " +
                                                             report_number(m.at("upper_95").get<double>()) + "]"
                                                       : std::string("- (one repeat)"),
                      seeds});
    }
    std::string md = "## Repeats\n\n" + std::to_string(repeats) + " search seeds on the same problem (problem seed " +
                     std::to_string(doc.at("scenario_seed").get<std::uint64_t>()) + "): the " + measure + " of each " +
                     "method, its mean over the repeats and the 95 % Student t interval of that mean (" +
                     (higher ? "higher" : "lower") + " is better). The first repeat is this folder's run; the others " +
                     "are complete run folders under `repeats/` (repeats.json, repeats.csv). A method whose repeats all " +
                     "give one value (a deterministic search from the study's gains) has a zero-width interval: ranked " +
                     "exactly for this problem, not for other scenario draws. Group `laws` (pareto) holds each law's " +
                     "front, the union of its methods' fronts: the laws ranked by the same rule.\n\n";
    md += markdown_table({"group", "method", "repeats", "mean", "standard deviation", "95 % interval", "search seeds"}, rows);
    std::vector<std::string> separated, overlapping;
    for (const auto& c : doc.at("comparisons")) {
      const std::string order = c.at("a_against_b").get<std::string>();
      const std::string a = c.at("a").get<std::string>(), b = c.at("b").get<std::string>();
      const std::string g = c.at("group").get<std::string>();
      if (order == "overlapping") overlapping.push_back(g + ": " + a + " / " + b);
      else separated.push_back(g + ": " + (order == "better" ? a + " better than " + b : b + " better than " + a));
    }
    if (!doc.at("comparisons").empty()) {
      md += "\nA method is called better than another only where their intervals separate. ";
      if (separated.empty()) md += "No interval separates from another: the repeats rank no method above another.";
      else {
        md += "Separated: ";
        for (std::size_t i = 0; i < separated.size(); ++i) md += (i ? "; " : "") + separated[i];
        md += ".";
      }
      if (!overlapping.empty()) {
        md += " Overlapping (no verdict): ";
        for (std::size_t i = 0; i < overlapping.size(); ++i) md += (i ? "; " : "") + overlapping[i];
        md += ".";
      }
      md += "\n";
    }
    return md + "\n";
  } catch (const nlohmann::json::exception& e) {
    throw StudyError(file.string() + ": corrupt repeats document (" + e.what() + ")");
  }
}

}  // namespace smctune
