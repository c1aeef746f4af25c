#include "report/run_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "report/atomic_file.hpp"
#include "report/gnuplot.hpp"
#include "report/markdown_html.hpp"
#include "report/repeats_report.hpp"
#include "report/run_report_sections.hpp"
#include "sim/plant_registry.hpp"
#include "study/study.hpp"
#include "util/study_error.hpp"

namespace smctune {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// The verb's result file, whose "provenance" object joins run.json's.
fs::path result_file(const std::string& verb, const fs::path& dir) {
  if (verb == "tune") return dir / "tuned.json";
  if (verb == "evaluate") return dir / "evaluate.json";
  if (verb == "fit") return dir / "fit.json";
  return dir / "pareto.json";
}

void flatten(const json& j, const std::string& prefix, std::vector<std::vector<std::string>>& rows) {
  for (const auto& [key, value] : j.items()) {
    const std::string name = prefix.empty() ? key : prefix + "." + key;
    if (value.is_object()) flatten(value, name, rows);
    else if (value.is_array() && !value.empty() && value.front().is_object()) {
      for (std::size_t i = 0; i < value.size(); ++i) flatten(value[i], name + "[" + std::to_string(i) + "]", rows);
    } else rows.push_back({name, report_value(value)});
  }
}

std::string regenerate_command(const json& record, const fs::path& dir) {
  std::string command = "smctune " + record["verb"].get<std::string>() + " " +
                        record["study_files"][0]["path"].get<std::string>();
  for (const auto& o : record["overrides"]) command += " --set " + o.get<std::string>();
  command += " --seed " + std::to_string(record["seed"].get<std::uint64_t>());
  if (record.contains("scenario_seed"))
    command += " --scenario-seed " + std::to_string(record["scenario_seed"].get<std::uint64_t>());
  const json options = record.value("options", json::object());
  if (options.contains("scenario_set") && !options["scenario_set"].get<std::string>().empty())
    command += " --scenarios " + options["scenario_set"].get<std::string>();
  if (options.contains("laws"))
    for (const auto& l : options["laws"]) command += " --law " + l.get<std::string>();
  // A --repeats run: as many search seeds as its repeats.json has runs per series.
  if (fs::exists(dir / "repeats.json")) {
    const json repeats = read_run_json(dir / "repeats.json");
    if (repeats.contains("series") && repeats["series"].is_array() && !repeats["series"].empty() &&
        repeats["series"][0].contains("runs") && repeats["series"][0]["runs"].is_array())
      command += " --repeats " + std::to_string(repeats["series"][0]["runs"].size());
  }
  return command + " --out DIR";
}

}  // namespace

const json& required_field(const json& j, const std::string& key, const fs::path& file) {
  if (!j.is_object() || !j.contains(key)) throw StudyError(file.string() + ": corrupt: no '" + key + "'");
  return j[key];
}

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

void check_gains_json(const json& gains, const std::string& key, const fs::path& file) {
  if (!gains.is_object()) throw StudyError(file.string() + ": key '" + key + "': rule an object of gains, got " + gains.type_name());
  for (const auto& [name, value] : gains.items()) {
    const std::string at = file.string() + ": key '" + key + "." + name + "': rule ";
    if (!value.is_number()) throw StudyError(at + "a number, got " + value.type_name());
    const double v = value.get<double>();
    if (!std::isfinite(v)) throw StudyError(at + "a finite number, got " + report_number(v));
    std::optional<std::string> broken;
    try {
      broken = real_parameter_rule_violation(name, v);
    } catch (const std::invalid_argument&) {
      throw StudyError(at + "a controller parameter (docs/parameters.md), got '" + name + "'");
    }
    if (broken) throw StudyError(at + *broken + ", got " + report_number(v));
  }
}

void check_every_gains_json(const json& document, const fs::path& file) {
  std::vector<std::pair<const json*, std::string>> pending{{&document, ""}};
  while (!pending.empty()) {
    const auto [node, path] = pending.back();
    pending.pop_back();
    if (node->is_object()) {
      for (const auto& [key, value] : node->items()) {
        const std::string inner = path.empty() ? key : path + "." + key;
        if (key == "gains") check_gains_json(value, inner, file);
        else pending.emplace_back(&value, inner);
      }
    } else if (node->is_array()) {
      for (std::size_t i = 0; i < node->size(); ++i) pending.emplace_back(&(*node)[i], path + "[" + std::to_string(i) + "]");
    }
  }
}

std::string plant_line(const PlantParams& plant) {
  const RegisteredPlant& p = registered_plant(plant.type);
  const auto coordinate = [](const PlantCoordinate& c) { return std::string(c.name) + " (" + std::string(c.unit) + ")"; };
  return "Plant `" + p.name + "`: x1 = " + coordinate(p.coordinates[0]) + ", x3 = " + coordinate(p.coordinates[1]) +
         ", u = " + coordinate(p.input) + ".\n\n";
}

std::string scenario_table(const ScenarioSet& set) {
  // The plant type's parameters by name (g, L, m1, m2 for the cart-pendulum and the crane).
  const RegisteredPlant& plant = registered_plant(set.scenarios.empty() ? 0 : set.scenarios.front().plant.type);
  std::vector<std::vector<std::string>> rows;
  for (const Scenario& s : set.scenarios) {
    std::vector<std::string> row{std::to_string(s.id), report_number(s.x0[0] * 57.29577951308232), report_number(s.x0[1]),
                                 report_number(s.x0[2]), report_number(s.x0[3])};
    for (std::size_t k = 0; k < plant.parameters.size(); ++k) row.push_back(report_number(s.plant.values[k]));
    row.insert(row.end(), {report_number(s.Ts), s.disturbance_name, report_number(s.disturbance_scale)});
    rows.push_back(std::move(row));
  }
  std::vector<std::string> header{"id", "x1 (deg)", "x2", "x3", "x4"};
  for (const PlantParameter& p : plant.parameters) header.emplace_back(p.name);
  header.insert(header.end(), {"Ts", "disturbance", "scale"});
  return markdown_table(header, rows);
}

namespace {

PreparedRunReport prepare(const fs::path& dir) {
  // Read and check everything first: a refusal writes nothing.
  const LoadedRun run = load_run_record(dir);
  const std::string verb = run.record["verb"].get<std::string>();
  ReportSection section;
  std::string title;
  if (verb == "tune") {
    section = tune_report_section(run, dir);
    title = "Tuning report";
  } else if (verb == "evaluate") {
    section = evaluate_report_section(run, dir);
    title = "Evaluation report";
  } else if (verb == "fit") {
    section = fit_report_section(run, dir);
    title = "Reaching-time fit report";
  } else if (verb == "pareto") {
    section = pareto_report_section(run, dir);
    title = "Pareto report";
  } else {
    throw StudyError((dir / "run.json").string() + ": corrupt: verb '" + verb + "' (tune, evaluate, fit or pareto)");
  }
  const json result = read_run_json(result_file(verb, dir));

  std::string md = "# " + title + ": " + run.study.name + "\n\n";
  if (!run.study.description.empty()) md += run.study.description + "\n\n";
  md += "Regenerate the run and this report with `" + regenerate_command(run.record, dir) + "` (the report alone: "
        "`smctune report DIR`). Everything above the provenance block is the same bytes for the same study and seed "
        "at any thread count.\n\n";
  md += section.markdown;
  // `--repeats R`: the spread over search seeds (report/repeats_report.hpp).
  if (fs::exists(dir / "repeats.json")) md += repeats_section(read_run_json(dir / "repeats.json"), dir / "repeats.json");
  md += "## Study\n\n";
  for (std::size_t i = 0; i < run.files.size(); ++i) {
    const StudySourceFile& f = run.files[i];
    md += (i == 0 ? std::string("The study `") : std::string("It extends `")) + f.path.string() + "` (" +
          std::to_string(f.bytes.size()) + " bytes, FNV-1a 64 `" + fnv1a64_hex(f.bytes) + "`), verbatim:\n\n" +
          markdown_code_block(f.bytes, "toml");
  }
  md += "Overrides (`--set`): " +
        (run.record["overrides"].empty() ? std::string("none") : run.record["overrides"].dump()) + "; seed " +
        std::to_string(run.study.search_seed) +
        (run.study.seed != run.study.search_seed ? ", scenario seed " + std::to_string(run.study.seed) : std::string()) +
        ".\n\n";
  md += std::string(report_provenance_marker) + "\n\n## Provenance\n\n";
  std::vector<std::vector<std::string>> rows;
  flatten(run.record["provenance"], "", rows);
  // The result file's own provenance, where it says something run.json's does not.
  if (result.is_object() && result.contains("provenance")) {
    std::vector<std::vector<std::string>> extra;
    flatten(result["provenance"], "", extra);
    for (auto& row : extra) {
      const bool same = std::any_of(rows.begin(), rows.end(), [&](const auto& r) { return r == row; });
      if (!same) rows.push_back({(result_file(verb, dir).filename().string() + ": ") + row[0], row[1]});
    }
  }
  md += markdown_table({"field", "value"}, rows);
  return {title + ": " + run.study.name, md, std::move(section.figures)};
}

}  // namespace

PreparedRunReport prepare_run_report(const fs::path& dir) {
  try {
    return prepare(dir);
  } catch (const nlohmann::json::exception& e) {
    // A field of the folder's JSON of another type than its writer writes (a string
    // where a number goes, ...): a corrupt folder, refused like the others (exit 2).
    throw StudyError(dir.string() + ": corrupt run folder: a JSON field of the wrong type or shape (" + e.what() + ")");
  }
}

RunReport write_prepared_report(const PreparedRunReport& prepared, const fs::path& out, const fs::path& run_dir) {
  // Figure data and scripts, figures, then the report.
  const fs::path figures = out / "report";
  for (const ReportFigure& f : prepared.figures) {
    for (const auto& [name, content] : f.data) write_file_atomic(figures / name, content);
    render_gnuplot(figures / (f.stem + ".gp"), f.script);
  }
  RunReport report{prepared.markdown, markdown_to_html(prepared.markdown, std::vector<fs::path>{out, run_dir}, prepared.title)};
  write_file_atomic(out / "report.md", report.markdown);
  write_file_atomic(out / "report.html", report.html);
  return report;
}

RunReport write_run_report(const fs::path& dir) { return write_prepared_report(prepare_run_report(dir), dir, dir); }

}  // namespace smctune
