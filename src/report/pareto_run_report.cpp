// The pareto sections of a run report (docs/reports.md "pareto"), rendered generically
// from whatever pareto.json holds, so that a change of its fields changes no code here:
// its scalar fields as one table, each array of objects (points, fronts, knees ...) as a
// table of their scalar fields (nested objects flattened with dots), and sections for
// every field whose name says hypervolume or knee, only when present. The figure the
// pareto verb drew (pareto.png) is shown when it exists.
#include <algorithm>
#include <set>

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

std::string objects_table(const json& array) {
  std::vector<std::string> header;
  std::vector<std::vector<std::pair<std::string, std::string>>> cells;
  for (const json& item : array) {
    std::vector<std::pair<std::string, std::string>> c;
    scalar_cells(item, "", c);
    for (const auto& [name, v] : c)
      if (std::find(header.begin(), header.end(), name) == header.end()) header.push_back(name);
    cells.push_back(std::move(c));
  }
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : cells) {
    std::vector<std::string> row(header.size(), "-");
    for (const auto& [name, v] : c) row[static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin())] = v;
    rows.push_back(std::move(row));
  }
  return markdown_table(header, rows);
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
      md += hashes + " " + title + "\n\n" + objects_table(value);
    } else if (value.is_object()) {
      md += hashes + " " + title + "\n\n";
      render(value, name, md, depth + 1);
    }
  }
}

}  // namespace

ReportSection pareto_report_section(const LoadedRun& run, const fs::path& dir) {
  (void)run;
  const fs::path file = dir / "pareto.json";
  const json p = read_run_json(file);
  if (!p.is_object()) throw StudyError(file.string() + ": corrupt: not a JSON object");
  ReportSection out;
  std::string& md = out.markdown;
  md += "## Pareto result\n\nEvery field of pareto.json";
  md += p.contains("provenance") ? " but its provenance (at the end)" : "";
  md += ", as written.\n\n";
  if (fs::exists(dir / "pareto.png")) md += "![pareto front](pareto.png)\n\n";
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
