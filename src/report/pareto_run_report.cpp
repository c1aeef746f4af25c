// The pareto sections of a run report (docs/reports.md "pareto"), rendered generically
// from whatever pareto.json holds, so that a change of its fields changes no code here:
// its scalar fields as one table, each array of objects (points, fronts, knees ...) as a
// table of their scalar fields (nested objects flattened with dots), and sections for
// every field whose name says hypervolume or knee, only when present. The figure the
// pareto verb drew (pareto.png) is shown when it exists.
#include <algorithm>
#include <set>

#include "analysis/run_csv.hpp"
#include "analysis/run_file_reading.hpp"
#include "analysis/run_gains_check.hpp"
#include "report/run_report_sections.hpp"
#include "util/study_error.hpp"

namespace smctune {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

void scalar_cells(const json& j, const std::string& prefix, std::vector<std::pair<std::string, std::string>>& out) {
  for (const auto& [key, value] : j.items()) {
    const std::string name = prefix.empty() ? key : prefix + "." + key;
    if (value.is_object()) scalar_cells(value, name, out);
    else if (!value.is_array()) out.emplace_back(name, report_value(value));
  }
}

// The scalar fields of each object as one table (columns: the union, in order of first
// appearance; "-" where an object lacks one).
std::string scalar_table(const std::vector<std::pair<std::string, const json*>>& items) {
  std::vector<std::string> header = {"point"};
  std::vector<std::vector<std::pair<std::string, std::string>>> cells;
  for (const auto& [label, item] : items) {
    std::vector<std::pair<std::string, std::string>> c;
    scalar_cells(*item, "", c);
    for (const auto& [name, v] : c)
      if (std::find(header.begin(), header.end(), name) == header.end()) header.push_back(name);
    cells.push_back(std::move(c));
  }
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    std::vector<std::string> row(header.size(), "-");
    row[0] = items[i].first;
    for (const auto& [name, v] : cells[i]) row[static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin())] = v;
    rows.push_back(std::move(row));
  }
  return markdown_table(header, rows);
}

// An array of objects: a table of their top-level scalars, then one table per nested
// object field (e.g. each point's gains), rows labelled by the object's "directory" or
// its index.
std::string objects_table(const json& array, const std::string& name) {
  std::vector<std::pair<std::string, const json*>> top;
  std::vector<std::string> nested;
  std::vector<json> flat;
  flat.reserve(array.size());
  for (std::size_t i = 0; i < array.size(); ++i) {
    const json& item = array[i];
    json scalars = json::object();
    for (const auto& [key, value] : item.items()) {
      if (value.is_object()) {
        if (std::find(nested.begin(), nested.end(), key) == nested.end()) nested.push_back(key);
      } else if (!value.is_array()) {
        scalars[key] = value;
      }
    }
    flat.push_back(scalars);
  }
  const auto label = [&](std::size_t i) {
    const json& item = array[i];
    return item.contains("directory") && item["directory"].is_string() ? item["directory"].get<std::string>() : std::to_string(i);
  };
  for (std::size_t i = 0; i < array.size(); ++i) top.emplace_back(label(i), &flat[i]);
  std::string md = scalar_table(top);
  for (const std::string& key : nested) {
    std::vector<std::pair<std::string, const json*>> rows;
    for (std::size_t i = 0; i < array.size(); ++i)
      if (array[i].contains(key) && array[i][key].is_object()) rows.emplace_back(label(i), &array[i][key]);
    md += "`" + name + "[]." + key + "`:\n\n" + scalar_table(rows);
  }
  return md;
}

bool mentions(const std::string& key, const char* word) { return key.find(word) != std::string::npos; }

void render(const json& j, const std::string& path, std::string& md, int depth) {
  std::vector<std::pair<std::string, std::string>> scalars;
  for (const auto& [key, value] : j.items())
    if (!value.is_object() && !value.is_array()) scalars.emplace_back(key, report_value(value));
    else if (value.is_array() && (value.empty() || !value.front().is_object())) scalars.emplace_back(key, value.dump());
  if (!scalars.empty()) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& [k, v] : scalars) rows.push_back({k, v});
    md += markdown_table({"field", "value"}, rows);
  }
  const std::string hashes(static_cast<std::size_t>(std::min(depth, 4)), '#');
  for (const auto& [key, value] : j.items()) {
    const std::string name = path.empty() ? key : path + "." + key;
    std::string title = "`" + name + "`";
    if (mentions(key, "hypervolume")) title = "Hypervolume: " + title;
    else if (mentions(key, "knee")) title = "Knee: " + title;
    if (value.is_array() && !value.empty() && value.front().is_object()) {
      md += hashes + " " + title + "\n\n" + objects_table(value, name);
    } else if (value.is_object()) {
      md += hashes + " " + title + "\n\n";
      render(value, name, md, depth + 1);
    }
  }
}

// The verdict and the hypervolume of every run, first, when pareto.json has them (the
// multi-objective layout: "verdict" {claim, outcome, text}, "runs" [{law, method,
// evaluations, front_size, hypervolume}]); the generic tables below repeat them in full.
std::string summary(const json& p) {
  std::string md;
  if (p.contains("verdict") && p["verdict"].is_object()) {
    const json& v = p["verdict"];
    const auto text = [&](const char* key) { return v.contains(key) ? report_value(v[key]) : std::string("-"); };
    md += "**Verdict** on \"" + text("claim") + "\": **" + text("outcome") + "**. " + text("text") + "\n\n";
  }
  if (p.contains("runs") && p["runs"].is_array() && !p["runs"].empty()) {
    const std::vector<std::string> columns = {"law", "method", "evaluations", "front_size", "hypervolume"};
    std::vector<std::vector<std::string>> rows;
    for (const json& run : p["runs"]) {
      std::vector<std::string> row;
      for (const std::string& c : columns) row.push_back(run.is_object() && run.contains(c) ? report_value(run[c]) : "-");
      rows.push_back(std::move(row));
    }
    md += "Hypervolume of each run (normalised by the reference box):\n\n" + markdown_table(columns, rows);
  }
  return md;
}

}  // namespace

ReportSection pareto_report_section(const LoadedRun& run, const fs::path& dir) {
  (void)run;
  const fs::path file = dir / "pareto.json";
  const json p = read_run_json(file);
  // The CSVs of the run (not shown, but part of it): checked.
  for (const char* csv : {"pareto.csv", "pareto_paper.csv", "hypervolume.csv"}) read_checked_run_csv(dir / csv);
  if (!p.is_object()) throw StudyError(file.string() + ": corrupt: not a JSON object");
  check_every_gains_json(p, file);  // every front point's and paper's gains by the study's rules
  ReportSection out;
  std::string& md = out.markdown;
  md += "## Pareto result\n\nEvery field of pareto.json";
  md += p.contains("provenance") ? " but its provenance (at the end)" : "";
  md += ", as written.\n\n";
  if (fs::exists(dir / "pareto.png")) md += "![pareto front](pareto.png)\n\n";
  if (fs::exists(dir / "hypervolume.png")) md += "![hypervolume against evaluations](hypervolume.png)\n\n";
  md += summary(p);
  json shown = p;
  shown.erase("provenance");
  render(shown, "", md, 3);
  // The tune result of each point, when the points name their directories.
  std::vector<std::string> tuned;
  for (const auto& [key, value] : shown.items())
    if (value.is_array())
      for (const json& item : value)
        if (item.is_object() && item.contains("directory") && item["directory"].is_string() &&
            fs::exists(dir / item["directory"].get<std::string>() / "tuned.json"))
          tuned.push_back(item["directory"].get<std::string>());
  if (!tuned.empty()) {
    md += "Each point's tune result: ";
    for (std::size_t i = 0; i < tuned.size(); ++i) md += (i ? ", " : "") + ("[" + tuned[i] + "](" + tuned[i] + "/tuned.json)");
    md += ".\n\n";
  }
  return out;
}

}  // namespace smctune
