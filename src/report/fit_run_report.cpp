// The fit sections of a run report (docs/reports.md "fit"): every Ceres fit's termination
// (the T(s0) model of each law, each gain-space surrogate of T_inf), the fitted
// parameters, the bounds against the supremum, the surrogates' held-out accuracy and the
// closed-loop check, all from fit.json.
#include <cstdio>

#include "analysis/run_file_reading.hpp"
#include "report/run_report_sections.hpp"
#include "util/study_error.hpp"

namespace smctune {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// "Termination: X" of a Ceres BriefReport (the whole text when it has none).
std::string ceres_termination(const std::string& report) {
  const std::string key = "Termination: ";
  const auto at = report.find(key);
  if (at == std::string::npos) return report;
  std::string t = report.substr(at + key.size());
  while (!t.empty() && (t.back() == '\n' || t.back() == ' ')) t.pop_back();
  return t;
}

std::string ceres_iterations(const std::string& report) {
  const std::string key = "Iterations: ";
  const auto at = report.find(key);
  if (at == std::string::npos) return "-";
  return report.substr(at + key.size(), report.find(',', at) - at - key.size());
}

}  // namespace

ReportSection fit_report_section(const LoadedRun& run, const fs::path& dir) {
  (void)run;
  const fs::path file = dir / "fit.json";
  const json f = read_run_json(file);
  const json& laws = required_field(f, "laws", file);
  const json& surrogate = required_field(f, "surrogate", file);
  ReportSection out;
  std::string& md = out.markdown;

  md += "## Fits and their termination\n\nEvery Ceres fit of the run; CONVERGENCE means a tolerance was met, "
        "NO_CONVERGENCE that the iteration limit stopped it.\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const json& l : laws) {
    const json& m = required_field(l, "model", file);
    const std::string report = m.value("termination", std::string());
    rows.push_back({"T(s0) model of " + l["law"].get<std::string>() + " (" + m.value("form", std::string("?")) + ")",
                    ceres_iterations(report), ceres_termination(report), report_value(m.value("max_relative_residual", json())),
                    m.value("usable", false) ? "usable" : "unusable"});
  }
  for (const json& m : required_field(surrogate, "models", file)) {
    const std::string report = m.value("termination", std::string());
    rows.push_back({"T_inf surrogate " + m.value("structure", std::string("?")), ceres_iterations(report),
                    ceres_termination(report), report_value(m.value("max_rel_error_holdout", json())), "R2 held out " +
                    report_value(m.value("r2_holdout", json()))});
  }
  md += markdown_table({"fit", "iterations", "termination", "max relative error", "quality"}, rows);

  md += "## Reaching-time models\n\n";
  for (const json& l : laws) {
    const json& m = l["model"];
    md += "### " + l["law"].get<std::string>() + "\n\n" + m.value("justification", std::string()) + "\n\n";
    std::vector<std::vector<std::string>> p;
    for (const json& q : m.value("parameters", json::array()))
      p.push_back({q.value("name", std::string()), report_value(q.value("value", json())),
                   report_value(q.value("standard_error", json()))});
    md += markdown_table({"parameter", "value", "standard error"}, p);
    md += "Supremum T_inf " + report_value(l.value("supremum", json())) + " s; analytic bound " +
          report_value(l.value("bound", json())) + " s; (22) as printed " + report_value(l.value("printed_bound", json())) +
          " s.\n\n";
  }
  if (std::filesystem::exists(dir / "reaching_time.png")) md += "![reaching time](reaching_time.png)\n\n";

  md += "## Gain-space surrogates of T_inf\n\n";
  std::vector<std::vector<std::string>> s;
  for (const json& m : surrogate["models"]) {
    std::string c;
    for (const auto& v : m.value("c", json::array())) c += (c.empty() ? "" : ", ") + report_value(v);
    s.push_back({m.value("structure", std::string()), c, report_value(m.value("r2_train", json())),
                 report_value(m.value("r2_holdout", json())), report_value(m.value("max_abs_error_holdout", json())),
                 report_value(m.value("max_rel_error_holdout", json()))});
  }
  md += markdown_table({"structure", "c", "R2 train", "R2 held out", "max abs error (s)", "max rel error"}, s);
  if (surrogate.contains("bound_tightness")) {
    const json& b = surrogate["bound_tightness"];
    md += "Corrected (22) over T_inf on " + report_value(b.value("samples", json())) + " sampled gain sets: min " +
          report_value(b.value("min_ratio", json())) + ", mean " + report_value(b.value("mean_ratio", json())) + ", max " +
          report_value(b.value("max_ratio", json())) + ", violations " + report_value(b.value("violations", json())) + ".\n\n";
  }
  if (f.contains("closed_loop") && f["closed_loop"].contains("largest_gap") && f["closed_loop"]["largest_gap"].is_object()) {
    const json& g = f["closed_loop"]["largest_gap"];
    md += "## Closed loop against the 1-D prediction\n\nLargest gap " + report_value(g.value("gap", json())) + " s (" +
          report_value(g.value("law", json())) + ", scenario " + report_value(g.value("scenario", json())) +
          ": measured " + report_value(g.value("measured", json())) + " s, predicted " +
          report_value(g.value("predicted", json())) + " s).\n\n";
  }
  return out;
}

}  // namespace smctune
