#include "report/tune_report.hpp"

#include <cmath>
#include <cstdio>
#include <tuple>

#include "objectives/objective_catalog.hpp"
#include "report/atomic_file.hpp"
#include "report/evaluation_report.hpp"
#include "report/tune_comparison_report.hpp"
#include "sim/controller_parameters.hpp"
#include "tune/constraint_residuals.hpp"
#include "tune/feasibility_ranking.hpp"
#include "tune/requirement_constraints.hpp"
#include "tune/tune_comparison.hpp"
#include "util/number_text.hpp"

namespace smctune {
namespace {

// A requirement check as tuned.json writes it: every limit's value, g, margin and whether it holds.
nlohmann::json requirement_check_json(const RequirementCheck& check) {
  nlohmann::json rows = nlohmann::json::array();
  for (const RequirementMargin& m : check.margins) {
    const ResolvedLimit& l = m.limit;
    nlohmann::json written = l.written.relative_to_baseline
                                 ? nlohmann::json{{"baseline", l.written.value}}
                                 : nlohmann::json(l.written.value);
    rows.push_back({{"requirement", l.label()},
                    {"objective", objective_catalog()[l.objective].name},
                    {"unit", objective_catalog()[l.objective].unit},
                    {"aggregate", to_string(l.aggregate)},
                    {"sense", to_string(l.sense)},
                    {"limit_as_written", written},
                    {"limit", l.limit},
                    {"value", m.value},
                    {"g", m.g},
                    {"margin", -m.g},
                    {"holds", m.holds}});
  }
  return {{"feasible", check.feasible}, {"total_violation", check.total_violation}, {"limits", rows}};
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
                      {"constraint_handling", s.constraint_handling},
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

// The study's [requirements] on each set (docs/requirements.md).
nlohmann::json requirements_json(const TuneStudyResult& r) {
  nlohmann::json req = {{"status", to_string(r.status)},
                        {"feasible_on_tuning_set", r.tuning.tuned_check.feasible},
                        {"tuning_set", requirement_check_json(r.tuning.tuned_check)},
                        {"baseline_tuning_set", requirement_check_json(r.tuning.baseline_check)}};
  if (r.heldout) {
    req["heldout_set"] = requirement_check_json(r.heldout->tuned_check);
    req["baseline_heldout_set"] = requirement_check_json(r.heldout->baseline_check);
  }
  if (r.status == TuneStatus::infeasible)
    req["note"] = "no evaluated point met every requirement on the tuning set; the gains are the least-violating "
                  "point found (least total scaled violation)";
  return req;
}

nlohmann::json set_json(const SetComparison& c, bool tuned) {
  return evaluation_to_json(tuned ? c.tuned : c.baseline, c.evaluator->cost(), c.evaluator->scenario_set());
}

}  // namespace

nlohmann::json controller_gains_json(const ControllerSpec& c) {
  nlohmann::json g = nlohmann::json::object();
  for (auto name : tunable_controller_parameters()) g[std::string(name)] = controller_parameter(c, name);
  return g;
}

nlohmann::json tune_result_json(const TuneStudyResult& r, const nlohmann::json& provenance) {
  const TuneSummary& summary = r.summary;
  nlohmann::json searched = nlohmann::json::object();
  const auto values = r.space.values(summary.best_decision);
  for (std::size_t i = 0; i < values.size(); ++i) searched[r.space.coordinates()[i].name] = values[i];
  const ControllerSpec baseline = r.space.controller(r.space.decision(r.space.baseline()));  // the search's start
  nlohmann::json doc = {{"study", r.study},
                        {"seed", r.seed},
                        {"law", to_string(r.settings.law)},
                        {"status", to_string(r.status)},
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
                        {"comparison", comparison_json(compare_with_baseline(r))}};
  if (r.status != TuneStatus::unconstrained) doc["requirements"] = requirements_json(r);
  doc["tuning_set"] = set_json(r.tuning, true);
  doc["tuning_set"]["per_scenario"] = per_scenario_json(r.tuning.tuned);
  doc["baseline_tuning_set"] = set_json(r.tuning, false);
  if (r.heldout_ideal) {
    doc["heldout_ideal_set"] = set_json(*r.heldout_ideal, true);
    doc["baseline_heldout_ideal_set"] = set_json(*r.heldout_ideal, false);
  }
  if (r.heldout) {
    doc["heldout_set"] = set_json(*r.heldout, true);
    doc["heldout_set"]["per_scenario"] = per_scenario_json(r.heldout->tuned);
    doc["baseline_heldout_set"] = set_json(*r.heldout, false);
  }
  if (r.heldout_same_estimator) {
    doc["same_estimator_moved"] = r.moved_estimator_keys;
    doc["baseline_same_estimator_gains"] = controller_gains_json(*r.same_estimator_baseline);
    doc["baseline_heldout_same_estimator_set"] = set_json(*r.heldout_same_estimator, false);
  }
  if (r.reach_time) {
    doc["reach_time_constraint"] = reach_time_json(*r.reach_time);
    doc["baseline_reach_time_constraint"] = reach_time_json(*r.baseline_reach_time);
  }
  doc["provenance"] = provenance;
  return doc;
}

// best_cost is the cost of the best point so far, ranked feasibility-first
// (tune/feasibility_ranking.hpp); violation = sum max(0, g_i) (0 without requirements).
std::string tune_history_csv(const TuneStudyResult& r) {
  std::string history = "evaluation,stage,algorithm,cost,violation,best_cost";
  for (const auto& c : r.space.coordinates()) history += "," + c.name;
  for (const auto& n : r.objective_names) history += "," + n;
  for (const auto& n : r.constraint_names) history += "," + n;
  history += "\n";
  RankedCandidate best{INFINITY, INFINITY};
  for (const EvaluationRecord& e : r.summary.history) {
    const RankedCandidate here{e.cost, record_violation(e, r.constraint_names.size())};
    if (e.index == 0 || ranks_before(here, best)) best = here;
    history += std::to_string(e.index) + "," + std::to_string(e.stage) + "," +
               r.settings.stages[static_cast<std::size_t>(e.stage)].algorithm + "," + number_text(e.cost) + "," +
               number_text(here.violation) + "," + number_text(best.cost);
    for (double v : r.space.values(e.decision)) history += "," + number_text(v);
    for (double v : e.objectives) history += "," + number_text(v);
    history += "\n";
  }
  return history;
}

std::string tune_comparison_csv(const TuneStudyResult& r) { return comparison_csv(compare_with_baseline(r)); }

std::string tune_comparison_table(const TuneStudyResult& r) { return comparison_table(compare_with_baseline(r)); }

std::string robustness_csv(const RobustnessCurves& curves) {
  std::string csv = "axis,value,gains,chattering_energy,chattering_tv,settling_time_x1,overshoot_x1,failures\n";
  // The tuned rows, then the baseline's: each curve's rows are contiguous (a plot's lines
  // connect consecutive rows of one curve).
  for (const bool tuned : {true, false})
    for (const RobustnessPoint& p : curves.points) {
      csv += p.axis + "," + number_text(p.value) + "," + (tuned ? "tuned" : "baseline");
      for (int m = 0; m < 4; ++m) csv += "," + number_text(tuned ? p.tuned[m] : p.baseline[m]);
      csv += "," + std::to_string(tuned ? p.tuned_failures : p.baseline_failures) + "\n";
    }
  return csv;
}

nlohmann::json write_tune_result(const std::filesystem::path& directory, const TuneStudyResult& result,
                                 const nlohmann::json& provenance) {
  const nlohmann::json doc = tune_result_json(result, provenance);
  write_file_atomic(directory / "history.csv", tune_history_csv(result));
  write_file_atomic(directory / "comparison.csv", tune_comparison_csv(result));
  if (result.robustness) write_file_atomic(directory / "robustness.csv", robustness_csv(*result.robustness));
  write_file_atomic(directory / "tuned.json", doc.dump(2) + "\n");
  return doc;
}

}  // namespace smctune
