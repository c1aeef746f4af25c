// The evaluate sections of a run report (docs/reports.md "evaluate"): every objective's
// distribution over the scenarios per law (a box plot with every scenario as a point,
// from metrics.csv), the aggregates of evaluate.json, and the worst scenarios.
#include <algorithm>
#include <cstdio>
#include <map>
#include <numeric>

#include "analysis/evaluate_run_review.hpp"
#include "analysis/run_csv.hpp"
#include "analysis/run_file_reading.hpp"
#include "objectives/objective_catalog.hpp"
#include "report/gnuplot.hpp"
#include "report/run_report_sections.hpp"
#include "sim/plant_registry.hpp"
#include "util/study_error.hpp"
#include "util/angle_units.hpp"

namespace smctune {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

double parse_cell(const std::string& text, const fs::path& file, std::size_t row) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size())
    throw StudyError(file.string() + ":" + std::to_string(row + 1) + ": corrupt: not a number, got '" + text + "'");
  return v;
}

// Median of the values (the mean of the two middle ones for an even count).
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string distribution_script(const std::vector<std::string>& laws, const std::vector<std::pair<std::string, std::size_t>>& panels,
                                std::size_t scenarios) {
  std::string body = "set datafile separator ','\nset grid ytics\nset style fill empty\nset boxwidth 0.5\n"
                     "set style boxplot nooutliers\nunset key\nset xrange [0.4:" + std::to_string(laws.size()) + ".6]\nset xtics (";
  for (std::size_t i = 0; i < laws.size(); ++i) body += (i ? ", '" : "'") + laws[i] + "' " + std::to_string(i + 1);
  body += ")\n";
  const std::size_t columns = panels.size() < 3 ? panels.size() : 3;
  const std::size_t rows = (panels.size() + columns - 1) / columns;
  body += "set multiplot layout " + std::to_string(rows) + "," + std::to_string(columns) +
          " title 'distribution over the scenarios (box: quartiles, whiskers 1.5 IQR; dots: every scenario)'\n";
  for (const auto& [name, column] : panels) {
    body += "set title '" + name + "'\nplot ";
    for (std::size_t i = 0; i < laws.size(); ++i) {
      char buf[600];
      std::snprintf(buf, sizeof buf,
                    "%s'distribution_%s.csv' using (%zu):%zu with boxplot lc %zu, "
                    "'distribution_%s.csv' using (%zu + 0.3*($2/%zu.0 - 0.5)):%zu with points pt 7 ps 0.4 lc %zu",
                    i ? ", " : "", laws[i].c_str(), i + 1, column, i + 1, laws[i].c_str(), i + 1,
                    std::max<std::size_t>(scenarios, 1), column, i + 1);
      body += buf;
    }
    body += "\n";
  }
  body += "unset multiplot\n";
  return png_and_svg_script("distribution", 1400, static_cast<int>(360 * rows + 60), body);
}

}  // namespace

namespace {

// metrics.csv of an evaluate folder, every value cell parsed, its rows grouped by law (in
// file order) and each law's row count checked against the scenario set.
struct EvaluateMetrics {
  fs::path file;
  std::vector<std::vector<std::string>> rows;       // the header first
  std::vector<std::string> laws;                    // in file order
  std::map<std::string, std::vector<std::size_t>> rows_of;
  const std::vector<std::string>& header() const { return rows.front(); }
  std::size_t column(const std::string& name) const {
    const auto it = std::find(header().begin(), header().end(), name);
    if (it == header().end()) throw StudyError(file.string() + ": corrupt: no column '" + name + "'");
    return static_cast<std::size_t>(it - header().begin());
  }
  double value(std::size_t row, std::size_t column) const { return parse_cell(rows[row][column], file, row); }
};

EvaluateMetrics read_metrics(const fs::path& dir, const json& evaluations, const fs::path& file, const ScenarioSet& set) {
  EvaluateMetrics m{dir / "metrics.csv", read_checked_run_csv(dir / "metrics.csv"), {}, {}};
  const auto& header = m.header();
  if (header.size() < 4 || header[0] != "law" || header[1] != "scenario")
    throw StudyError(m.file.string() + ": corrupt: header must start with law,scenario,status,failed");
  for (std::size_t i = 1; i < m.rows.size(); ++i) {
    const std::string& law = m.rows[i][0];
    if (!m.rows_of.contains(law)) m.laws.push_back(law);
    m.rows_of[law].push_back(i);
    for (std::size_t c = 3; c < header.size(); ++c) parse_cell(m.rows[i][c], m.file, i);
  }
  for (const json& ev : evaluations) {
    const std::string law = required_field(ev, "law", file).get<std::string>();
    if (!m.rows_of.contains(law) || m.rows_of[law].size() != set.scenarios.size())
      throw StudyError(m.file.string() + ": corrupt: law " + law + " has " +
                       std::to_string(m.rows_of.contains(law) ? m.rows_of[law].size() : 0) + " rows, the set " +
                       std::to_string(set.scenarios.size()) + " scenarios");
  }
  return m;
}

// The objectives plotted: the cost terms first, then the usual ones (at most nine).
std::vector<std::string> plotted_objectives(const json& evaluations) {
  std::vector<std::string> plotted;
  const auto add = [&](const std::string& n) {
    if (std::find(plotted.begin(), plotted.end(), n) == plotted.end() && plotted.size() < 9) plotted.push_back(n);
  };
  if (!evaluations.empty() && evaluations[0].contains("terms"))
    for (const json& term : evaluations[0]["terms"]) add(term["objective"].get<std::string>());
  for (const char* n : {"settling_time_x1", "settling_time_x3", "overshoot_x1", "chattering_tv", "max_abs_u", "effort"}) add(n);
  return plotted;
}

// ## Distribution over the scenarios: every objective's min, median (from metrics.csv),
// mean, p90, max (evaluate.json's aggregates), and the figure of the plotted ones.
void distribution_section(const json& evaluations, const EvaluateMetrics& m, const std::vector<std::string>& plotted,
                          const ScenarioSet& set, const fs::path& file, ReportSection& out) {
  std::string& md = out.markdown;
  md += "## Distribution over the scenarios\n\nFrom metrics.csv (failed runs penalised); mean, p90 and max are "
        "evaluate.json's aggregates, the median and the minimum are computed here from metrics.csv.\n\n";
  std::vector<std::vector<std::string>> dist_rows;
  for (const auto& info : objective_catalog()) {
    const std::string name(info.name);
    const std::size_t c = m.column(name);
    for (const json& ev : evaluations) {
      const std::string law = ev["law"].get<std::string>();
      std::vector<double> values;
      for (std::size_t r : m.rows_of.at(law)) values.push_back(m.value(r, c));
      const json& agg = required_field(required_field(ev, "aggregated", file), name, file);
      dist_rows.push_back({name, law, std::string(info.unit), report_number(*std::min_element(values.begin(), values.end())),
                           report_number(median(values)), report_value(agg["mean"]), report_value(agg["p90"]),
                           report_value(agg["max"])});
    }
  }
  md += "![distribution](report/distribution.png)\n\n";
  md += markdown_table({"objective", "law", "unit", "min", "median", "mean", "p90", "max"}, dist_rows);
  ReportFigure figure{"distribution", "", {}};
  std::vector<std::pair<std::string, std::size_t>> panels;
  for (const auto& n : plotted) panels.emplace_back(n, m.column(n) + 1);
  figure.script = distribution_script(m.laws, panels, set.scenarios.size());
  const auto& header = m.header();
  for (const auto& law : m.laws) {
    std::string csv;
    for (std::size_t c = 0; c < header.size(); ++c) csv += (c ? "," : "") + header[c];
    csv += "\n";
    for (std::size_t r : m.rows_of.at(law)) {
      for (std::size_t c = 0; c < header.size(); ++c) csv += (c ? "," : "") + m.rows[r][c];
      csv += "\n";
    }
    figure.data.push_back({"distribution_" + law + ".csv", csv});
  }
  out.figures.push_back(std::move(figure));
}

// ## Worst scenarios: the five worst of each law by `ranking`, with their coordinates.
std::string worst_section(const EvaluateMetrics& m, const std::string& ranking, const ScenarioSet& set) {
  const std::size_t rc = m.column(ranking);
  std::string md = "## Worst scenarios\n\nThe five worst scenarios of each law by `" + ranking + "`:\n\n";
  std::vector<std::vector<std::string>> worst_rows;
  // The plant's uncertain parameters: m1 and L where the type has them, else all of its own.
  const RegisteredPlant& plant = registered_plant(set.scenarios.empty() ? 0 : set.scenarios.front().plant.type);
  std::vector<std::size_t> shown;
  for (std::string_view name : {"m1", "L"})
    if (auto i = plant.parameter_index(name)) shown.push_back(*i);
  if (shown.empty())
    for (std::size_t i = 0; i < plant.parameters.size(); ++i) shown.push_back(i);
  for (const auto& law : m.laws) {
    std::vector<std::size_t> rows = m.rows_of.at(law);
    std::stable_sort(rows.begin(), rows.end(), [&](std::size_t a, std::size_t b) { return m.value(a, rc) > m.value(b, rc); });
    for (std::size_t i = 0; i < rows.size() && i < 5; ++i) {
      const std::size_t id = static_cast<std::size_t>(m.value(rows[i], 1));
      if (id >= set.scenarios.size()) throw StudyError(m.file.string() + ": corrupt: scenario " + std::to_string(id));
      const Scenario& s = set.scenarios[id];
      std::vector<std::string> row{law, std::to_string(id), m.rows[rows[i]][2], report_number(m.value(rows[i], rc)),
                                   report_number(s.x0[0] * degrees_per_radian)};
      for (std::size_t k : shown) row.push_back(report_number(s.plant.values[k]));
      row.push_back(s.disturbance_name);
      worst_rows.push_back(std::move(row));
    }
  }
  std::vector<std::string> worst_header{"law", "scenario", "status", ranking, "x1(0) (deg)"};
  for (std::size_t k : shown) worst_header.emplace_back(plant.parameters[k].name);
  worst_header.emplace_back("disturbance");
  return md + markdown_table(worst_header, worst_rows);
}

}  // namespace

ReportSection evaluate_report_section(const LoadedRun& run, const EvaluateRunReview& review, const fs::path& dir) {
  const fs::path file = dir / "evaluate.json";
  const json& evaluations = review.evaluate["evaluations"];  // checked by analysis/evaluate_run_review.cpp
  const ScenarioSet& set = review.set;
  const EvaluateMetrics metrics = read_metrics(dir, evaluations, file, set);

  ReportSection out;
  std::string& md = out.markdown;
  md += "## Result\n\nScenario set `" + set.name + "`, " + std::to_string(set.scenarios.size()) + " scenarios.\n\n";
  std::vector<std::vector<std::string>> cost_rows;
  for (const json& ev : evaluations)
    cost_rows.push_back({ev["law"].get<std::string>(), report_value(ev["cost"]), report_value(ev["failures"]),
                         report_value(ev["success_rate"])});
  md += markdown_table({"law", "cost J", "failed runs", "success rate"}, cost_rows);
  const std::vector<std::string> plotted = plotted_objectives(evaluations);
  distribution_section(evaluations, metrics, plotted, set, file, out);
  md += worst_section(metrics, plotted.front(), set);
  md += "## Scenarios\n\n" + plant_line(run.study.plant) + "The set `" + set.name + "` as resolved from the study:\n\n" +
        scenario_table(set);
  return out;
}

}  // namespace smctune
