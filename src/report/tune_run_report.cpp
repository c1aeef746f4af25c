// The tune sections of a run report (docs/reports.md "tune"): summary, gains with their
// bounds, every objective of both gain sets per set, requirement margins, convergence per
// stage (history.csv), and the responses x1, x3, u, s1 of the best, median and worst
// scenario of the tuning set, tuned over baseline, re-simulated from tuned.json's gains.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/run_csv.hpp"
#include "analysis/run_file_reading.hpp"
#include "analysis/tune_run_review.hpp"
#include "report/gnuplot.hpp"
#include "report/run_report_sections.hpp"
#include "report/validation_report.hpp"
#include "report/simulation_report.hpp"
#include "sim/plant_registry.hpp"
#include "util/study_error.hpp"
#include "util/angle_units.hpp"

namespace smctune {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

double cell_number(const std::string& text, const fs::path& file, std::size_t row, const std::string& column) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size())
    throw StudyError(file.string() + ": row " + std::to_string(row) + ", column '" + column + "': not a number, got '" + text + "'");
  return v;
}

std::string active_bound(const json& free, double value) {
  const double lo = free["lower"].get<double>(), hi = free["upper"].get<double>();
  const bool log = free.value("log", false);
  const auto at = [&](double x) { return log ? std::log(x) : x; };
  const double span = at(hi) - at(lo);
  if (!(span > 0.0)) return "fixed";
  if (at(value) - at(lo) <= 1e-3 * span) return "lower";
  if (at(hi) - at(value) <= 1e-3 * span) return "upper";
  return "-";
}

// The plotted columns t, x1, x3, u, s1 with 6 significant digits (a figure's data, small).
std::string response_csv(const std::vector<Sample>& trajectory) {
  std::string out = "t,x1,x3,u,s1\n";
  char line[160];
  for (const Sample& s : trajectory) {
    std::snprintf(line, sizeof line, "%.6g,%.6g,%.6g,%.6g,%.6g\n", s.t, s.x[0], s.x[2], s.u, s.s1);
    out += line;
  }
  return out;
}

std::string verdict_of(double improvement) {
  if (improvement > 0.0) return "better";
  if (improvement < 0.0) return "worse";
  return "same";
}

// x3_label: "x3 (<unit>)" of the plant's actuated coordinate.
std::string responses_script(const std::string& x3_label) {
  std::string body = "set datafile separator ','\nset grid\nset key top right font ',8'\n";
  body += "set multiplot layout 4,3 title 'tuned (solid) over baseline (dashed): best, median and worst scenario'\n";
  const char* roles[] = {"best", "median", "worst"};
  const struct {
    int column;
    double scale;
    const char* label;
  } rows[] = {{2, degrees_per_radian, "x1 (deg)"}, {3, 1.0, x3_label.c_str()}, {4, 1.0, "u"}, {5, 1.0, "s1"}};
  for (const auto& row : rows) {
    for (const char* role : roles) {
      char buf[512];
      std::snprintf(buf, sizeof buf,
                    "set title '%s'\nset ylabel '%s'\nset xlabel 't (s)'\n"
                    "plot 'response_%s_baseline.csv' using 1:($%d*%g) with lines dt 2 lw 1.2 lc rgb '#888888' title 'baseline', "
                    "'response_%s_tuned.csv' using 1:($%d*%g) with lines lw 1.5 lc rgb '#0060c0' title 'tuned'\n",
                    role, row.label, role, row.column, row.scale, role, row.column, row.scale);
      body += buf;
    }
  }
  body += "unset multiplot\n";
  return png_and_svg_script("responses", 1500, 1300, body);
}

std::string convergence_script(std::size_t stages) {
  std::string body = "set datafile separator ','\nset grid\nset key top right\nset xlabel 'evaluation'\n"
                     "set ylabel 'cost J'\nset logscale y\nset title 'best cost so far (line) and each evaluation (dots), per stage'\n"
                     "set yrange [*:*]\nplot ";
  for (std::size_t s = 0; s < stages; ++s) {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "%s'convergence.csv' using 1:($2==%zu?$3:1/0) with points pt 7 ps 0.3 lc %zu notitle, "
                  "'convergence.csv' using 1:($2==%zu?$4:1/0) with lines lw 2 lc %zu title 'stage %zu'",
                  s ? ", " : "", s, s + 1, s, s + 1, s);
    body += buf;
  }
  body += "\n";
  return png_and_svg_script("convergence", 1000, 500, body);
}

// The headline metrics of the answer, in the order a control engineer reads them.
constexpr const char* kHeadline[] = {"settling_time_x1", "settling_time_x3", "overshoot_x1", "max_abs_u",
                                     "final_abs_x3", "chattering_energy", "chattering_tv", "chattering_energy_applied"};

const json* set_of_role(const json& comparison, const std::string& role) {
  for (const json& s : comparison)
    if (s.value("role", std::string()) == role) return &s;
  return nullptr;
}

const json* objective_row(const json& set, const std::string& name) {
  for (const json& o : set.at("objectives"))
    if (o.at("objective").get<std::string>() == name) return &o;
  return nullptr;
}

// "## Answer": feasibility, then which metrics got better and which worse (and by how
// much) on the held-out set on the rig and in the ideal loop, before any table.
std::string answer_section(const json& t) {
  const json& comparison = t.at("comparison");
  std::string md = "## Answer\n\n";
  const std::string status = t.at("status").get<std::string>();
  md += status == "feasible"     ? "**The tuned gains are feasible**: every requirement holds on the tuning set"
        : status == "infeasible" ? "**The tuned gains are infeasible**: no evaluated point met every requirement on the "
                                   "tuning set (these are the least-violating gains)"
                                 : "The study states no requirements";
  const json* tuning = set_of_role(comparison, "tuning");
  const json* heldout = set_of_role(comparison, "heldout");
  const json* ideal = set_of_role(comparison, "heldout_ideal");
  const json* same = set_of_role(comparison, "heldout_same_estimator");
  if (heldout)
    md += std::string("; on the held-out set they ") +
          (heldout->value("requirements_hold", false) ? "hold too" : "do **not** all hold") + ".";
  else md += ".";
  md += "\n\n";
  if (same) {
    // The settings of the velocity estimator the search changed, tuned (baseline).
    std::string moved;
    const json& g = t.at("gains");
    const json& b = t.at("baseline_gains");
    for (const json& key : t.value("same_estimator_moved", json::array())) {
      const std::string name = key.get<std::string>();
      moved += (moved.empty() ? "" : ", ") + name;
      if (g.contains(name) && b.contains(name))
        moved += " " + report_value(g.at(name)) + " (baseline " + report_value(b.at(name)) + ")";
    }
    md += "The search also moved the velocity estimator, which is software: " + moved +
          ". The last column compares the tuned gains with the baseline gains behind the tuned estimator, on the "
          "held-out set on the rig: what the gains add to the estimator. Against that baseline the requirements " +
          (same->value("requirements_hold", false) ? std::string("hold too") : std::string("do **not** all hold")) +
          ".\n\n";
  }
  const json* shown = heldout ? heldout : tuning;
  if (!shown) return md;
  std::vector<std::string> header = {"metric (mean)", std::string(heldout ? "held-out" : "tuning") + (ideal ? ", on the rig" : "")};
  if (ideal) header.push_back("held-out, ideal model");
  if (same) header.push_back("held-out, on the rig, baseline behind the tuned estimator");
  std::vector<std::vector<std::string>> rows;
  for (const char* name : kHeadline) {
    const json* o = objective_row(*shown, name);
    if (!o) continue;
    std::vector<std::string> row = {name, report_percent(o->at("relative_improvement").get<double>()) + " (" +
                                              verdict_of(o->at("relative_improvement").get<double>()) + ")"};
    for (const json* other : {ideal, same}) {
      if (!other) continue;
      const json* oi = objective_row(*other, name);
      row.push_back(oi ? report_percent(oi->at("relative_improvement").get<double>()) + " (" +
                             verdict_of(oi->at("relative_improvement").get<double>()) + ")"
                       : "-");
    }
    rows.push_back(row);
  }
  md += "Change of the tuned over the baseline gains, (baseline - tuned) / |baseline| (> 0: better):\n\n" +
        markdown_table(header, rows);
  std::string worse;
  for (const json& o : shown->at("objectives")) {
    const double r = o.at("relative_improvement").get<double>();
    if (r < -0.01) worse += (worse.empty() ? "" : ", ") + o.at("objective").get<std::string>() + " " + report_percent(r);
  }
  md += "Worse by more than 1 % on the " + std::string(heldout ? "held-out" : "tuning") + " set" +
        (ideal ? " on the rig" : "") + ": " + (worse.empty() ? std::string("none") : worse) + ".\n\n";
  md += "![responses](report/responses.png)\n\n";
  return md;
}

std::string robustness_script() {
  std::string body = "set datafile separator ','\nset grid\nset key top left font ',8'\n";
  body += "set multiplot layout 4,3 title 'tuned (solid) and baseline (dashed) on the held-out set, one rig property varied'\n";
  const struct {
    const char* axis;
    const char* label;
    bool log;
  } axes[] = {{"encoder", "x1 encoder (counts/rev)", true}, {"noise", "x1 noise (deg rms)", false},
              {"delay", "measurement delay (samples)", false}};
  const char* metrics[] = {"chattering energy (u^2/s)", "chattering TV (u)", "settling x1 (s)", "overshoot x1 (deg)"};
  for (int m = 0; m < 4; ++m)
    for (const auto& a : axes) {
      char buf[900];
      const double scale = m == 3 ? degrees_per_radian : 1.0;
      std::snprintf(buf, sizeof buf,
                    "%s\nset xlabel '%s'\nset ylabel '%s'\n"
                    "plot 'robustness.csv' using ((strcol(1) eq '%s' && strcol(3) eq 'baseline') ? $2 : 1/0):($%d*%g) "
                    "with linespoints dt 2 lc rgb '#888888' title 'baseline', "
                    "'robustness.csv' using ((strcol(1) eq '%s' && strcol(3) eq 'tuned') ? $2 : 1/0):($%d*%g) "
                    "with linespoints lw 1.5 lc rgb '#0060c0' title 'tuned'\n",
                    a.log ? "set logscale x 2" : "unset logscale x", a.label, metrics[m], a.axis, 4 + m, scale, a.axis,
                    4 + m, scale);
      body += buf;
    }
  body += "unset multiplot\n";
  return png_and_svg_script("robustness", 1500, 1300, body);
}

void objectives_tables(const json& comparison, const fs::path& file, std::string& md) {
  for (const json& set : comparison) {
    const std::string name = required_field(set, "set", file).get<std::string>();
    md += "### Set `" + name + "` (" + set.value("role", std::string("?")) + ", " + report_value(set.value("scenarios", json())) +
          " scenarios)\n\n";
    md += "Cost J: baseline " + report_value(set["cost"]["baseline"]) + ", tuned " + report_value(set["cost"]["tuned"]) +
          "; failed runs: baseline " + report_value(set["failures"]["baseline"]) + ", tuned " +
          report_value(set["failures"]["tuned"]) + ". Change = (baseline - tuned) / |baseline| for a lower-is-better "
          "objective (> 0: the tuned gains are better).\n\n";
    std::vector<std::vector<std::string>> rows;
    for (const json& o : required_field(set, "objectives", file))
      rows.push_back({o["objective"].get<std::string>(), o["aggregate"].get<std::string>(), o["unit"].get<std::string>(),
                      o["direction"].get<std::string>() + " is better", report_value(o["baseline"]), report_value(o["tuned"]),
                      report_percent(o["relative_improvement"].get<double>()),
                      verdict_of(o["relative_improvement"].get<double>())});
    md += markdown_table({"objective", "aggregate", "unit", "direction", "baseline", "tuned", "change", "tuned is"}, rows);
    if (set.contains("requirements") && !set["requirements"].empty()) {
      md += "Requirements on `" + name + "` (margin = how far inside its limit, as a fraction of the limit; < 0: "
            "violated):\n\n";
      std::vector<std::vector<std::string>> req;
      for (const json& r : set["requirements"])
        req.push_back({r.value("requirement", std::string()), report_value(r.value("limit", json())),
                       report_value(r.value("baseline", json())), report_value(r.value("baseline_margin", json())),
                       report_value(r.value("tuned", json())), report_value(r.value("tuned_margin", json())),
                       r.value("tuned_holds", false) ? "holds" : "violated"});
      md += markdown_table({"requirement", "limit", "baseline", "baseline margin", "tuned", "tuned margin", "tuned"}, req);
    }
  }
}

}  // namespace

namespace {

// history.csv of a tune folder, its rows checked against tuned.json's evaluation count.
struct TuneHistory {
  fs::path file;
  std::vector<std::vector<std::string>> rows;  // the header first
  /// The index of column `name`; StudyError when there is none.
  std::size_t column(const std::string& name) const {
    const std::vector<std::string>& header = rows.front();
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw StudyError(file.string() + ": no column '" + name + "'");
    return static_cast<std::size_t>(it - header.begin());
  }
};

TuneHistory read_history(const fs::path& dir, const json& t) {
  TuneHistory h{dir / "history.csv", read_checked_run_csv(dir / "history.csv")};
  for (const char* name : {"evaluation", "stage", "cost", "best_cost"}) h.column(name);
  if (h.rows.size() < 2) throw StudyError(h.file.string() + ": no evaluation rows");
  if (h.rows.size() - 1 != t["evaluations"].get<std::size_t>())
    throw StudyError(h.file.string() + ": " + std::to_string(h.rows.size() - 1) + " rows, but tuned.json says " +
                     std::to_string(t["evaluations"].get<std::size_t>()) + " evaluations");
  return h;
}

// ## Gains: the searched coordinates (bounds, baseline, tuned, active bound) and every gain.
std::string gains_section(const json& t, const TuneHistory& history, const fs::path& file) {
  const json& settings = t["settings"];
  std::string md = "## Gains\n\nThe searched coordinates (baseline: the search's start, evaluation 0 of history.csv; active bound: "
                   "within 0.1 % of the range, in log space for a log coordinate):\n\n";
  std::vector<std::vector<std::string>> free_rows;
  for (const json& f : required_field(settings, "free", file)) {
    const std::string name = f["name"].get<std::string>();
    const double tuned = required_field(t["searched"], name, file).get<double>();
    free_rows.push_back({name, report_value(f["lower"]), report_value(f["upper"]), f.value("log", false) ? "log" : "linear",
                         report_number(cell_number(history.rows[1][history.column(name)], history.file, 1, name)),
                         report_number(tuned), active_bound(f, tuned)});
  }
  md += markdown_table({"coordinate", "lower", "upper", "scale", "baseline", "tuned", "active bound"}, free_rows);
  md += "Every controller parameter (eps2 follows from continuity k + k1 + k2 = eps1 + eps2 for the PDPRL):\n\n";
  std::vector<std::vector<std::string>> gain_rows;
  for (const auto& [name, value] : t["gains"].items()) {
    const double base = required_field(t["baseline_gains"], name, file).get<double>();
    const double tuned = value.get<double>();
    gain_rows.push_back({name, report_number(base), report_number(tuned),
                         base != 0.0 ? report_percent((tuned - base) / std::abs(base)) : std::string("-")});
  }
  md += markdown_table({"parameter", "baseline", "tuned", "tuned / baseline - 1"}, gain_rows);
  md += "Residuals of the tuned gains: continuity k + k1 + k2 - eps1 - eps2 = " +
        report_value(t["residuals"].value("continuity_k_k1_k2_minus_eps1_eps2", json())) + ".\n\n";
  return md;
}

// ## Robustness (a study on a rig: robustness.csv, computed by `tune`), when present.
void robustness_section(const fs::path& dir, ReportSection& out) {
  if (!fs::exists(dir / "robustness.csv")) return;
  const auto rows = read_checked_run_csv(dir / "robustness.csv");  // header, columns, numbers checked
  std::string csv;
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) line += (c ? "," : "") + row[c];
    csv += line + "\n";
  }
  out.markdown += "## Robustness\n\nThe tuned and the baseline gains on the held-out set while one property of the rig is "
                  "varied (the others as the study's rig): encoder counts per revolution (x3's resolution scaled with "
                  "it), white noise on the measured angle x1 (and on x3 the same angle where x3 is an angle, 0.1 m times it "
                  "where x3 is a position), measurement delay. "
                  "robustness.csv holds the values.\n\n![robustness](report/robustness.png)\n\n";
  out.figures.push_back({"robustness", robustness_script(), {{"robustness.csv", csv}}});
}

// ## Convergence: the stages and the best cost over the evaluations (history.csv).
void convergence_section(const json& t, const TuneHistory& history, ReportSection& out) {
  std::string& md = out.markdown;
  md += "## Convergence\n\n";
  std::vector<std::vector<std::string>> stage_rows;
  std::size_t stage_index = 0;
  for (const json& s : t["stages"]) {
    stage_rows.push_back({std::to_string(stage_index++), report_value(s.value("algorithm", json())),
                          report_value(s.value("first_evaluation", json())), report_value(s.value("evaluations", json())),
                          report_value(s.value("best_cost", json())), report_value(s.value("nlopt_result", json())),
                          report_value(s.value("termination", json())), report_value(s.value("constraint_handling", json()))});
  }
  md += markdown_table({"stage", "algorithm", "first evaluation", "evaluations", "best cost at its end", "NLopt result",
                        "termination", "constraints"},
                       stage_rows);
  const std::size_t c_eval = history.column("evaluation"), c_stage = history.column("stage"),
                    c_cost = history.column("cost"), c_best = history.column("best_cost");
  const fs::path& history_file = history.file;
  std::string convergence_csv = "evaluation,stage,cost,best_cost\n";
  for (std::size_t i = 1; i < history.rows.size(); ++i) {
    const auto& row = history.rows[i];
    // Every cell parsed (a corrupt history fails here, before anything is written).
    cell_number(row[c_eval], history_file, i, "evaluation");
    cell_number(row[c_stage], history_file, i, "stage");
    cell_number(row[c_cost], history_file, i, "cost");
    cell_number(row[c_best], history_file, i, "best_cost");
    convergence_csv += row[c_eval] + "," + row[c_stage] + "," + row[c_cost] + "," + row[c_best] + "\n";
  }
  md += "Best cost " + report_value(json(cell_number(history.rows[1][c_best], history_file, 1, "best_cost"))) +
        " at evaluation 0, " +
        report_value(json(cell_number(history.rows.back()[c_best], history_file, history.rows.size() - 1, "best_cost"))) +
        " at the last (history.csv).\n\n![convergence](report/convergence.png)\n\n";
  out.figures.push_back({"convergence", convergence_script(t["stages"].size()), {{"convergence.csv", convergence_csv}}});
}

// ## Responses of the best, median and worst scenario of the tuning set, ranked by the
// first cost term, re-simulated for the tuned and the baseline gains (analysis/).
void responses_section(const Study& study, const TuneRunReview& review, ReportSection& out) {
  const std::string& ranking = review.ranking;
  std::string& md = out.markdown;
  md += "## Responses\n\nScenarios of the tuning set `" + review.tuning_set.name + "` ranked by the tuned gains' `" + ranking +
        "` (the first cost term); re-simulated here from tuned.json's gains (every 20 ms plotted) by the scalar "
        "backend, which records trajectories. tuned.json's value comes from the tuning backend (batch by default): the "
        "two agree to the backends' tolerance in the ideal loop, and drift apart where a rig quantises the "
        "measurements, chattering most (docs/batch-backend.md).\n\n";
  const std::string x3_label = "x3 (" + std::string(registered_plant(study.plant.type).coordinates[1].unit) + ")";
  ReportFigure responses{"responses", responses_script(x3_label), {}};
  std::vector<std::vector<std::string>> pick_rows;
  for (const TuneResponse& r : review.responses) {
    const Scenario& scenario = review.tuning_set.scenarios[r.index];
    pick_rows.push_back({r.role, std::to_string(scenario.id), report_number(scenario.x0[0] * degrees_per_radian),
                         scenario.disturbance_name, report_number(r.recorded),
                         report_number(r.tuned_value) + (r.recorded_failed ? " (failed run)" : ""),
                         std::string(to_string(r.tuned.status)), report_number(r.baseline_value),
                         std::string(to_string(r.baseline.status))});
    responses.data.push_back({"response_" + r.role + "_tuned.csv", response_csv(r.tuned.trajectory)});
    responses.data.push_back({"response_" + r.role + "_baseline.csv", response_csv(r.baseline.trajectory)});
  }
  md += markdown_table({"scenario", "id", "x1(0) (deg)", "disturbance", ranking + " tuned (tuned.json)",
                        ranking + " tuned (re-simulated)", "tuned run", ranking + " baseline (re-simulated)", "baseline run"},
                       pick_rows);
  md += "![responses](report/responses.png)\n\n";
  out.figures.push_back(std::move(responses));
}

}  // namespace

ReportSection tune_report_section(const LoadedRun& run, const TuneRunReview& review, const fs::path& dir) {
  const fs::path file = dir / "tuned.json";
  const json& t = review.tuned;  // read and checked by analysis/tune_run_review.cpp
  const TuneHistory history = read_history(dir, t);
  read_checked_run_csv(dir / "comparison.csv");  // not shown, but part of the run: checked
  const Study& study = run.study;

  ReportSection out;
  std::string& md = out.markdown;
  md += answer_section(t);
  md += "## Result\n\n";
  md += markdown_table({"law", "status", "termination", "evaluations", "budget", "best evaluation", "cost J"},
                       {{t["law"].get<std::string>(), t["status"].get<std::string>(), t["termination"].get<std::string>(),
                         report_value(t["evaluations"]), report_value(t["evaluation_budget"]),
                         report_value(t["best_evaluation"]), report_value(t["cost"])}});
  md += gains_section(t, history, file);
  md += "## Objectives and requirements\n\n";
  objectives_tables(t["comparison"], file, md);
  robustness_section(dir, out);
  // Worst cases (`smctune validate`), when the folder has them for these gains.
  if (fs::exists(dir / "validate.json")) md += validation_markdown(read_run_json(dir / "validate.json"));
  convergence_section(t, history, out);
  responses_section(study, review, out);

  const ScenarioSet& set = review.tuning_set;
  md += "## Scenarios\n\n" + plant_line(study.plant) + "The tuning set `" + set.name +
        "` as resolved from the study:\n\n" + scenario_table(set);
  if (review.heldout_set) md += "The held-out set `" + review.heldout_set->name + "`:\n\n" + scenario_table(*review.heldout_set);
  return out;
}

}  // namespace smctune
