#include "report/run_report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "report/atomic_file.hpp"
#include "report/gnuplot.hpp"
#include "report/markdown_html.hpp"
#include "report/run_report_sections.hpp"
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
  const json options = record.value("options", json::object());
  if (options.contains("scenario_set") && !options["scenario_set"].get<std::string>().empty())
    command += " --scenarios " + options["scenario_set"].get<std::string>();
  if (options.contains("laws"))
    for (const auto& l : options["laws"]) command += " --law " + l.get<std::string>();
  (void)dir;
  return command + " --out DIR";
}

}  // namespace

const json& required_field(const json& j, const std::string& key, const fs::path& file) {
  if (!j.is_object() || !j.contains(key)) throw StudyError(file.string() + ": corrupt: no '" + key + "'");
  return j[key];
}

std::vector<std::vector<std::string>> read_run_csv(const fs::path& file) {
  const std::string text = read_run_text(file);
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
  return rows;
}

std::string scenario_table(const ScenarioSet& set) {
  std::vector<std::vector<std::string>> rows;
  for (const Scenario& s : set.scenarios)
    rows.push_back({std::to_string(s.id), report_number(s.x0[0] * 57.29577951308232), report_number(s.x0[1]),
                    report_number(s.x0[2]), report_number(s.x0[3]), report_number(s.plant.g), report_number(s.plant.L),
                    report_number(s.plant.m1), report_number(s.plant.m2), report_number(s.Ts), s.disturbance_name,
                    report_number(s.disturbance_scale)});
  return markdown_table({"id", "x1 (deg)", "x2", "x3", "x4", "g", "L", "m1", "m2", "Ts", "disturbance", "scale"}, rows);
}

RunReport write_run_report(const fs::path& dir) {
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
  md += "## Study\n\n";
  for (std::size_t i = 0; i < run.files.size(); ++i) {
    const StudySourceFile& f = run.files[i];
    md += (i == 0 ? std::string("The study `") : std::string("It extends `")) + f.path.string() + "` (" +
          std::to_string(f.bytes.size()) + " bytes, FNV-1a 64 `" + fnv1a64_hex(f.bytes) + "`), verbatim:\n\n" +
          markdown_code_block(f.bytes, "toml");
  }
  md += "Overrides (`--set`): " +
        (run.record["overrides"].empty() ? std::string("none") : run.record["overrides"].dump()) + "; seed " +
        std::to_string(run.study.seed) + ".\n\n";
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

  // Write: figure data and scripts, figures, then the report.
  const fs::path figures = dir / "report";
  for (const ReportFigure& f : section.figures) {
    for (const auto& [name, content] : f.data) write_file_atomic(figures / name, content);
    render_gnuplot(figures / (f.stem + ".gp"), f.script);
  }
  RunReport report{md, markdown_to_html(md, dir, title + ": " + run.study.name)};
  write_file_atomic(dir / "report.md", report.markdown);
  write_file_atomic(dir / "report.html", report.html);
  return report;
}

}  // namespace smctune
