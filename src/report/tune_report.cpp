#include "report/tune_report.hpp"

#include <cmath>
#include <cstdio>

#include "objectives/objective_catalog.hpp"
#include "report/atomic_file.hpp"
#include "report/evaluation_report.hpp"
#include "report/provenance_json.hpp"
#include "sim/controller_parameters.hpp"
#include "tune/constraint_residuals.hpp"

namespace smctune {
namespace {

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

nlohmann::json residuals_json(const ControllerSpec& c, const ParameterSpace& space) {
  return {{"continuity_k_k1_k2_minus_eps1_eps2", continuity_residual(c.gains)},
          {"eps2", c.gains.eps2},
          {"fixed_time_alpha1_alpha2_minus_2", fixed_time_alpha_residual(c.gains)},
          {"fixed_time_beta1_beta2_minus_2", fixed_time_beta_residual(c.gains)},
          {"continuity_binds", space.law() == LawKind::pdprl},
          {"fixed_time_imposed", space.fixed_time()}};
}

nlohmann::json per_scenario_json(const Evaluation& e) {
  nlohmann::json rows = nlohmann::json::array();
  const auto catalog = objective_catalog();
  for (std::size_t i = 0; i < e.scenarios.size(); ++i) {
    const ScenarioOutcome& s = e.scenarios[i];
    nlohmann::json values = nlohmann::json::object();
    for (std::size_t k = 0; k < objective_count; ++k) values[std::string(catalog[k].name)] = s.values[k];
    rows.push_back({{"scenario", i}, {"status", to_string(s.status)}, {"failed", s.failed}, {"objectives", values}});
  }
  return rows;
}

nlohmann::json settings_json(const TuneSettings& s) {
  nlohmann::json free = nlohmann::json::array();
  for (const auto& p : s.free) free.push_back({{"name", p.name}, {"lower", p.lower}, {"upper", p.upper}, {"log", p.log_scale}});
  nlohmann::json fixed = nlohmann::json::object();
  for (const auto& p : s.fixed) fixed[p.name] = p.value;
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& st : s.stages)
    stages.push_back({{"algorithm", st.algorithm},
                      {"local", st.local},
                      {"max_evaluations", st.max_evaluations},
                      {"max_time", st.max_time},
                      {"ftol_rel", st.ftol_rel},
                      {"xtol_rel", st.xtol_rel},
                      {"population", st.population},
                      {"initial_step", st.initial_step},
                      {"local_max_evaluations", st.local_max_evaluations}});
  return {{"law", to_string(s.law)},
          {"constraint", to_string(s.constraint)},
          {"equality_tolerance", s.equality_tolerance},
          {"max_time", s.max_time},
          {"nonfinite_cost", s.nonfinite_cost},
          {"scenario_set", s.scenario_set},
          {"heldout_set", s.heldout_set},
          {"free", free},
          {"fixed", fixed},
          {"stages", stages}};
}

nlohmann::json stages_json(const TuneSummary& summary) {
  nlohmann::json stages = nlohmann::json::array();
  for (const StageSummary& s : summary.stages)
    stages.push_back({{"algorithm", s.algorithm},
                      {"local", s.local},
                      {"nlopt_seed", s.nlopt_seed},
                      {"evaluations", s.evaluations},
                      {"first_evaluation", s.first_evaluation},
                      {"best_cost", s.best_cost},
                      {"nlopt_result", s.nlopt_result},
                      {"termination", s.termination.text()}});
  return stages;
}

nlohmann::json reach_time_json(const ReachTimeCheck& c) {
  const auto finite_or_null = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json j = {{"model", c.surrogate ? "surrogate" : "exact"},
                      {"reach_time_max", c.reach_time_max},
                      {"reach_time", finite_or_null(c.reach_time)},
                      {"residual", finite_or_null(c.reach_time - c.reach_time_max)},
                      {"penalty", c.penalty},
                      {"exact_reach_time", finite_or_null(c.exact_reach_time)}};
  if (c.model) {
    j["surrogate"] = {{"structure", to_string(c.model->structure)},
                      {"c", c.model->c},
                      {"r2_holdout", c.model->r2_holdout},
                      {"max_rel_error_holdout", c.model->max_rel_error_holdout}};
  }
  return j;
}

nlohmann::json provenance_json(const TuneSummary& summary, const Provenance& p) {
  nlohmann::json j = smctune::provenance_json(p);
  j["wall_time_s"] = summary.wall_time;
  j["replayed_evaluations"] = summary.replayed;
  return j;
}

// Calls row(set name, metric, relative improvement) for the tuning set, then the held-out set.
template <class Row>
void for_each_comparison(const TuneStudyResult& r, Row row) {
  const auto compare = [&](const SetComparison& c) {
    for (const ComparedMetric& m : compared_metrics(c.baseline, c.tuned))
      row(c.evaluator->scenario_set().name, m, relative_improvement(m.baseline, m.tuned));
  };
  compare(r.tuning);
  if (r.heldout) compare(*r.heldout);
}

nlohmann::json comparison_json(const TuneStudyResult& r) {
  nlohmann::json comparison = nlohmann::json::array();
  for_each_comparison(r, [&](const std::string& set, const ComparedMetric& m, double improvement) {
    comparison.push_back({{"set", set}, {"metric", m.name}, {"baseline", m.baseline}, {"tuned", m.tuned},
                          {"relative_improvement", improvement}});
  });
  return comparison;
}

nlohmann::json set_json(const SetComparison& c, bool tuned) {
  return evaluation_to_json(tuned ? c.tuned : c.baseline, *c.evaluator);
}

}  // namespace

nlohmann::json controller_gains_json(const ControllerSpec& c) {
  nlohmann::json g = nlohmann::json::object();
  for (auto name : tunable_controller_parameters()) g[std::string(name)] = controller_parameter(c, name);
  return g;
}

nlohmann::json tune_result_json(const TuneStudyResult& r, const Provenance& provenance) {
  const TuneSummary& summary = r.summary;
  nlohmann::json searched = nlohmann::json::object();
  const auto values = r.space.values(summary.best_decision);
  for (std::size_t i = 0; i < values.size(); ++i) searched[r.space.coordinates()[i].name] = values[i];
  const ControllerSpec& baseline = r.space.baseline();
  nlohmann::json doc = {{"study", r.study},
                        {"seed", r.seed},
                        {"law", to_string(r.settings.law)},
                        {"termination", summary.termination.text()},
                        {"interrupted", summary.interrupted},
                        {"evaluations", summary.history.size()},
                        {"evaluation_budget", r.settings.total_evaluation_budget()},
                        {"best_evaluation", summary.best_index},
                        {"cost", summary.best_cost},
                        {"gains", controller_gains_json(r.tuned)},
                        {"searched", searched},
                        {"residuals", residuals_json(r.tuned, r.space)},
                        {"baseline_gains", controller_gains_json(baseline)},
                        {"baseline_residuals", residuals_json(baseline, r.space)},
                        {"settings", settings_json(r.settings)},
                        {"stages", stages_json(summary)},
                        {"comparison", comparison_json(r)}};
  doc["tuning_set"] = set_json(r.tuning, true);
  doc["tuning_set"]["per_scenario"] = per_scenario_json(r.tuning.tuned);
  doc["baseline_tuning_set"] = set_json(r.tuning, false);
  if (r.heldout) {
    doc["heldout_set"] = set_json(*r.heldout, true);
    doc["heldout_set"]["per_scenario"] = per_scenario_json(r.heldout->tuned);
    doc["baseline_heldout_set"] = set_json(*r.heldout, false);
  }
  if (r.reach_time) {
    doc["reach_time_constraint"] = reach_time_json(*r.reach_time);
    doc["baseline_reach_time_constraint"] = reach_time_json(*r.baseline_reach_time);
  }
  doc["provenance"] = provenance_json(summary, provenance);
  return doc;
}

std::string tune_history_csv(const TuneStudyResult& r) {
  std::string history = "evaluation,stage,algorithm,cost,best_cost";
  for (const auto& c : r.space.coordinates()) history += "," + c.name;
  for (const auto& n : r.objective_names) history += "," + n;
  history += "\n";
  double best = INFINITY;
  for (const EvaluationRecord& e : r.summary.history) {
    best = std::min(best, e.cost);
    history += std::to_string(e.index) + "," + std::to_string(e.stage) + "," +
               r.settings.stages[static_cast<std::size_t>(e.stage)].algorithm + "," + number(e.cost) + "," + number(best);
    for (double v : r.space.values(e.decision)) history += "," + number(v);
    for (double v : e.objectives) history += "," + number(v);
    history += "\n";
  }
  return history;
}

std::string tune_comparison_csv(const TuneStudyResult& r) {
  std::string csv = "set,metric,baseline,tuned,relative_improvement\n";
  for_each_comparison(r, [&](const std::string& set, const ComparedMetric& m, double improvement) {
    csv += set + "," + m.name + "," + number(m.baseline) + "," + number(m.tuned) + "," + number(improvement) + "\n";
  });
  return csv;
}

std::string tune_comparison_table(const TuneStudyResult& r) {
  std::string table;
  char line[256];
  std::snprintf(line, sizeof line, "%-10s %-24s %14s %14s %12s\n", "set", "metric", "baseline", "tuned", "improvement");
  table += line;
  for_each_comparison(r, [&](const std::string& set, const ComparedMetric& m, double improvement) {
    std::snprintf(line, sizeof line, "%-10s %-24s %14.6g %14.6g %+11.1f%%\n", set.c_str(), m.name.c_str(), m.baseline,
                  m.tuned, 100.0 * improvement);
    table += line;
  });
  return table;
}

nlohmann::json write_tune_result(const std::filesystem::path& directory, const TuneStudyResult& result,
                                 const Provenance& provenance) {
  const nlohmann::json doc = tune_result_json(result, provenance);
  write_file_atomic(directory / "history.csv", tune_history_csv(result));
  write_file_atomic(directory / "comparison.csv", tune_comparison_csv(result));
  write_file_atomic(directory / "tuned.json", doc.dump(2) + "\n");
  return doc;
}

}  // namespace smctune
