#include "report/run_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "analysis/run_csv.hpp"
#include "analysis/run_file_reading.hpp"
#include "analysis/run_gains_check.hpp"
#include "report/atomic_file.hpp"
#include "util/seed_mixing.hpp"
#include "report/gnuplot.hpp"
#include "report/markdown_html.hpp"
#include "report/repeats_report.hpp"
#include "report/run_report_sections.hpp"
#include "sim/plant_registry.hpp"
#include "util/study_error.hpp"
#include "util/angle_units.hpp"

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
    std::vector<std::string> row{std::to_string(s.id), report_number(s.x0[0] * degrees_per_radian), report_number(s.x0[1]),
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

PreparedRunReport prepare(const RunReview& review, const fs::path& dir) {
  // Everything the sections need was read and checked by analysis/: a refusal writes nothing.
  const LoadedRun& run = review.run;
  const std::string& verb = review.verb;
  ReportSection section;
  std::string title;
  if (verb == "tune" && review.tune) {
    section = tune_report_section(run, *review.tune, dir);
    title = "Tuning report";
  } else if (verb == "evaluate" && review.evaluate) {
    section = evaluate_report_section(run, *review.evaluate, dir);
    title = "Evaluation report";
  } else if (verb == "fit") {
    section = fit_report_section(run, dir);
    title = "Reaching-time fit report";
  } else if (verb == "pareto") {
    section = pareto_report_section(run, dir);
    title = "Pareto report";
  } else {
    throw std::invalid_argument("prepare_run_report: a review of verb '" + verb +
                                "' without its part (review_run_folder builds it)");
  }
  // The verb's result document: the review's copy where it read one, else from the folder.
  const json result = review.tune       ? review.tune->tuned
                      : review.evaluate ? review.evaluate->evaluate
                                        : read_run_json(result_file(verb, dir));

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

PreparedRunReport prepare_run_report(const RunReview& review, const fs::path& dir) {
  try {
    return prepare(review, dir);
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

RunReport write_run_report(const RunReview& review, const fs::path& dir) {
  return write_prepared_report(prepare_run_report(review, dir), dir, dir);
}

}  // namespace smctune
