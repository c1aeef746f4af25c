#include "analysis/run_csv.hpp"

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "analysis/run_file_reading.hpp"
#include "sim/plant_registry.hpp"
#include "util/study_error.hpp"

namespace smctune {

namespace fs = std::filesystem;

std::vector<std::vector<std::string>> read_run_csv(const fs::path& file) {
  return parse_run_csv(read_run_text(file), file, RunCsvLayout{{}, false, {}});
}

RunCsvLayout scenarios_csv_layout(const PlantParams& plant) {
  RunCsvLayout layout{{"id", "x1_deg", "x1", "x2", "x3", "x4"}, true, {"disturbance", "rig"}};
  for (const PlantParameter& p : registered_plant(plant.type).parameters) layout.header.emplace_back(p.name);
  layout.header.insert(layout.header.end(), {"Ts", "disturbance", "disturbance_scale", "rig"});
  return layout;
}

std::optional<RunCsvLayout> run_csv_layout(std::string_view name) {
  // As the writers write them: src/report/tune_report.cpp, src/report/tune_comparison_report.cpp,
  // src/report/evaluation_report.cpp, src/report/pareto_report.cpp.
  if (name == "history.csv")
    return RunCsvLayout{{"evaluation", "stage", "algorithm", "cost", "violation", "best_cost"}, false, {"algorithm"}};
  if (name == "comparison.csv")
    return RunCsvLayout{{"set", "role", "kind", "metric", "aggregate", "direction", "unit", "Ts", "baseline", "tuned",
                         "limit", "relative_improvement", "baseline_margin", "tuned_margin", "tuned_holds"},
                        true,
                        {"set", "role", "kind", "metric", "aggregate", "direction", "unit", "tuned_holds"}};
  if (name == "metrics.csv") return RunCsvLayout{{"law", "scenario", "status", "failed"}, false, {"law", "status"}};
  if (name == "scenarios.csv") return scenarios_csv_layout(PlantParams{});
  if (name == "pareto.csv")
    return RunCsvLayout{{"law", "method", "evaluation", "speed", "chattering", "feasible", "violation"}, false, {"law", "method"}};
  if (name == "pareto_paper.csv")
    return RunCsvLayout{{"law", "speed", "chattering", "feasible", "heldout_speed", "heldout_chattering", "heldout_feasible"},
                        true,
                        {"law"}};
  if (name == "robustness.csv")
    return RunCsvLayout{{"axis", "value", "gains", "chattering_energy", "chattering_tv", "settling_time_x1", "overshoot_x1",
                         "failures"},
                        true,
                        {"axis", "gains"}};
  if (name == "hypervolume.csv") return RunCsvLayout{{"law", "method", "evaluations", "hypervolume"}, true, {"law", "method"}};
  return std::nullopt;
}

std::vector<std::vector<std::string>> read_checked_run_csv(const fs::path& file) {
  const auto layout = run_csv_layout(file.filename().string());
  if (!layout) throw std::invalid_argument("read_checked_run_csv: no layout for " + file.string());
  return parse_run_csv(read_run_text(file), file, *layout);
}

std::vector<std::vector<std::string>> parse_run_csv(std::string_view text_view, const fs::path& file,
                                                    const RunCsvLayout& layout) {
  const std::string text(text_view);
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream cs(line);
    while (std::getline(cs, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    if (!rows.empty() && cells.size() != rows.front().size())
      throw StudyError(file.string() + ":" + std::to_string(rows.size() + 1) + ": corrupt: " + std::to_string(cells.size()) +
                       " columns, the header has " + std::to_string(rows.front().size()));
    rows.push_back(std::move(cells));
  }
  if (rows.empty()) throw StudyError(file.string() + ": corrupt: empty");
  const auto cut = [](const std::string& cell) {
    return cell.size() <= 64 ? cell : cell.substr(0, 64) + "... (" + std::to_string(cell.size()) + " characters)";
  };
  const std::vector<std::string>& header = rows.front();
  const bool header_ok = layout.exact ? header == layout.header
                                      : header.size() >= layout.header.size() &&
                                            std::equal(layout.header.begin(), layout.header.end(), header.begin());
  if (!header_ok) {
    std::string expected;
    for (const auto& h : layout.header) expected += (expected.empty() ? "" : ",") + h;
    std::string got;
    for (const auto& h : header) got += (got.empty() ? "" : ",") + h;
    throw StudyError(file.string() + ":1: corrupt: rule the header " + expected + (layout.exact ? "" : ",...") + ", got '" +
                     cut(got) + "'");
  }
  for (std::size_t r = 1; r < rows.size(); ++r)
    for (std::size_t c = 0; c < header.size(); ++c) {
      const std::string& cell = rows[r][c];
      if (cell.empty() || std::find(layout.words.begin(), layout.words.end(), header[c]) != layout.words.end()) continue;
      char* end = nullptr;
      std::strtod(cell.c_str(), &end);
      if (end != cell.c_str() + cell.size())
        throw StudyError(file.string() + ":" + std::to_string(r + 1) + ": corrupt: column '" + cut(header[c]) +
                         "': rule a number or empty, got '" + cut(cell) + "'");
    }
  return rows;
}

}  // namespace smctune
