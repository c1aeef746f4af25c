#include "tune/tune_study.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include <Eigen/Core>
#include <nlopt.hpp>
#include <tbb/version.h>
#include <toml++/toml.h>

#include "evaluate/evaluation_report.hpp"
#include "evaluate/evaluator.hpp"
#include "report/atomic_file.hpp"
#include "study/study_error.hpp"
#include "tune/constraint_residuals.hpp"
#include "tune/reach_time_constraint.hpp"
#include "tune/controller_parameters.hpp"
#include "tune/evaluation_log.hpp"
#include "tune/feasibility_ranking.hpp"
#include "tune/requirement_constraints.hpp"
#include "tune/tune_comparison.hpp"
#include "study/requirements_section.hpp"

namespace smctune {
namespace {

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// The objectives logged with every evaluation: failures, then each objective's mean.
std::vector<std::string> logged_objective_names() {
  std::vector<std::string> names = {"failures"};
  for (const auto& o : objective_catalog()) names.push_back("mean_" + std::string(o.name));
  return names;
}

CostSample cost_sample(const Evaluation& e) {
  CostSample s;
  s.cost = e.cost;
  s.objectives.push_back(static_cast<double>(e.failures));
  for (const auto& a : e.aggregated) s.objectives.push_back(a.mean);
  return s;
}

nlohmann::json gains_json(const ControllerSpec& c) {
  nlohmann::json g = nlohmann::json::object();
  for (auto name : tunable_controller_parameters()) g[std::string(name)] = controller_parameter(c, name);
  return g;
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

std::string command_output(const char* command) {
  std::string out;
  if (FILE* p = ::popen(command, "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    ::pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

nlohmann::json provenance_json(const TuneSummary& summary, const TuneStudyOptions& options) {
  int major = 0, minor = 0, bugfix = 0;
  nlopt::version(major, minor, bugfix);
  const std::string commit = command_output("git rev-parse HEAD 2>/dev/null");
  const std::string dirty = command_output("git status --porcelain --untracked-files=no 2>/dev/null | head -1");
  return {{"wall_time_s", summary.wall_time},
          {"replayed_evaluations", summary.replayed},
          {"resumed", options.resume},
          {"threads", options.threads},
          {"git_commit", commit.empty() ? "unknown" : commit},
          {"git_dirty", !dirty.empty()},
          {"smctune", SMCTUNE_VERSION},
          {"nlopt", std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(bugfix)},
          {"tbb", std::to_string(TBB_VERSION_MAJOR) + "." + std::to_string(TBB_VERSION_MINOR)},
          {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                        std::to_string(EIGEN_MINOR_VERSION)},
          {"tomlplusplus", std::to_string(TOML_LIB_MAJOR) + "." + std::to_string(TOML_LIB_MINOR) + "." +
                               std::to_string(TOML_LIB_PATCH)},
          {"nlohmann_json", std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                                std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                                std::to_string(NLOHMANN_JSON_VERSION_PATCH)},
          {"compiler", __VERSION__}};
}

}  // namespace

std::string_view to_string(TuneStatus status) {
  switch (status) {
    case TuneStatus::unconstrained: return "unconstrained";
    case TuneStatus::feasible: return "feasible";
    case TuneStatus::infeasible: return "infeasible";
  }
  return "unconstrained";
}

TuneStudyResult tune_study(const Study& study, const TuneStudyOptions& options) {
  // 1. Validate everything before anything is written.
  const toml::table* section = study.document["tune"].as_table();
  const std::string origin = study.source.empty() ? std::string("study") : study.source.string();
  if (!section) throw StudyError(origin + ": key 'tune': rule `smctune tune` needs a [tune] section, got none");
  const TuneSettings settings = parse_tune_settings(*section, origin);
  const ParameterSpace space = ParameterSpace::build(study, settings);
  const Evaluator tuning(study, settings.scenario_set);
  std::unique_ptr<Evaluator> heldout;
  if (!settings.heldout_set.empty()) heldout = std::make_unique<Evaluator>(study, settings.heldout_set);

  const RequirementsSpec requirements = requirements_section(study);
  const LawKind law = settings.law;
  // The baseline: the study's gains as the search space represents them, i.e. the
  // search's start point (the unit-box map rounds them in the last bits, or clamps them
  // into the box), so that the start meets every "baseline" limit exactly. Requirement
  // limits resolve on each set against the baseline gains there.
  const ControllerSpec baseline = space.controller(space.decision(space.baseline()));
  const Evaluation baseline_tuning = tuning.evaluate(baseline, law);
  std::optional<Evaluation> baseline_heldout;
  if (heldout) baseline_heldout = heldout->evaluate(baseline, law);
  const std::vector<ResolvedLimit> tuning_limits = resolve_requirements(requirements, &baseline_tuning);
  const std::vector<ResolvedLimit> heldout_limits =
      heldout ? resolve_requirements(requirements, &*baseline_heldout) : std::vector<ResolvedLimit>{};

  TuningCost cost;
  cost.objective_names = logged_objective_names();
  cost.constraint_names = constraint_names(tuning_limits);
  const std::optional<ReachTimeConstraint> reach_limit =
      ReachTimeConstraint::from_settings(settings, space.fixed_time(), study.seed);
  cost.evaluate = [&tuning, &reach_limit, &tuning_limits, law](const ControllerSpec& c) {
    const Evaluation e = tuning.evaluate(c, law);
    CostSample sample = cost_sample(e);
    sample.constraints = constraint_values(tuning_limits, e);
    if (reach_limit) sample.cost += reach_limit->penalty(c.gains);
    return sample;
  };
  std::vector<std::string> logged_names = cost.objective_names;
  logged_names.insert(logged_names.end(), cost.constraint_names.begin(), cost.constraint_names.end());

  // 2. Tune (the log is the first thing written).
  const std::filesystem::path out = options.out_dir;
  const std::uint64_t fingerprint = fnv1a64(options.fingerprint_text);
  EvaluationLog log(out / "evaluations.log", fingerprint, space.dimension(), logged_names, options.resume);
  ProgressReporter progress(options.progress);
  TuneRunOptions run;
  run.seed = study.seed;
  run.log = &log;
  run.interrupt = options.interrupt;
  run.progress = &progress;
  TuneSummary summary = run_tuner(space, cost, settings, run);
  progress.finish(summary.interrupted ? "interrupted after " + std::to_string(summary.history.size()) +
                                            " evaluations; writing the best point so far"
                                      : "");

  // 3. The tuned and the baseline gains on both sets.
  const ControllerSpec tuned = space.controller(summary.best_decision);
  const Evaluation tuned_tuning = tuning.evaluate(tuned, law);
  std::optional<Evaluation> tuned_heldout;
  if (heldout) tuned_heldout = heldout->evaluate(tuned, law);
  std::vector<SetComparison> sets;
  sets.push_back({tuning.scenario_set().name, "tuning", &baseline_tuning, &tuned_tuning,
                  check_requirements(tuning_limits, baseline_tuning), check_requirements(tuning_limits, tuned_tuning)});
  if (heldout)
    sets.push_back({heldout->scenario_set().name, "heldout", &*baseline_heldout, &*tuned_heldout,
                    check_requirements(heldout_limits, *baseline_heldout),
                    check_requirements(heldout_limits, *tuned_heldout)});
  const TuneStatus status = requirements.empty()           ? TuneStatus::unconstrained
                            : sets[0].tuned_check.feasible ? TuneStatus::feasible
                                                           : TuneStatus::infeasible;

  // 4. Outputs.
  const ComparisonOutputs comparison = compare_with_baseline(sets);
  const std::string& table = comparison.table;
  const std::string& comparison_csv = comparison.csv;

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
                      {"termination", s.termination}});
  nlohmann::json searched = nlohmann::json::object();
  const auto values = space.values(summary.best_decision);
  for (std::size_t i = 0; i < values.size(); ++i) searched[space.coordinates()[i].name] = values[i];

  nlohmann::json doc = {{"study", study.name},
                        {"seed", study.seed},
                        {"law", to_string(law)},
                        {"status", to_string(status)},
                        {"termination", summary.termination},
                        {"interrupted", summary.interrupted},
                        {"evaluations", summary.history.size()},
                        {"evaluation_budget", settings.total_evaluation_budget()},
                        {"best_evaluation", summary.best_index},
                        {"cost", summary.best_cost},
                        {"gains", gains_json(tuned)},
                        {"searched", searched},
                        {"residuals", residuals_json(tuned, space)},
                        {"baseline_gains", gains_json(baseline)},
                        {"baseline_residuals", residuals_json(baseline, space)},
                        {"settings", settings_json(settings)},
                        {"stages", stages},
                        {"comparison", comparison.json}};
  if (!requirements.empty()) {
    nlohmann::json req = {{"status", to_string(status)},
                          {"feasible_on_tuning_set", sets[0].tuned_check.feasible},
                          {"tuning_set", requirement_check_json(sets[0].tuned_check)},
                          {"baseline_tuning_set", requirement_check_json(sets[0].baseline_check)}};
    if (heldout) {
      req["heldout_set"] = requirement_check_json(sets[1].tuned_check);
      req["baseline_heldout_set"] = requirement_check_json(sets[1].baseline_check);
    }
    if (status == TuneStatus::infeasible)
      req["note"] = "no evaluated point met every requirement on the tuning set; the gains are the least-violating "
                    "point found (least total scaled violation)";
    doc["requirements"] = req;
  }
  doc["tuning_set"] = evaluation_to_json(tuned_tuning, tuning);
  doc["tuning_set"]["per_scenario"] = per_scenario_json(tuned_tuning);
  doc["baseline_tuning_set"] = evaluation_to_json(baseline_tuning, tuning);
  if (heldout) {
    doc["heldout_set"] = evaluation_to_json(*tuned_heldout, *heldout);
    doc["heldout_set"]["per_scenario"] = per_scenario_json(*tuned_heldout);
    doc["baseline_heldout_set"] = evaluation_to_json(*baseline_heldout, *heldout);
  }
  if (reach_limit) {
    doc["reach_time_constraint"] = reach_limit->to_json(tuned.gains);
    doc["baseline_reach_time_constraint"] = reach_limit->to_json(baseline.gains);
  }
  doc["provenance"] = provenance_json(summary, options);

  // history.csv
  // history.csv: best_cost is the cost of the best point so far, ranked feasibility-first
  // (src/tune/feasibility_ranking.hpp); violation = sum max(0, g_i) (0 without requirements).
  std::string history = "evaluation,stage,algorithm,cost,violation,best_cost";
  for (const auto& c : space.coordinates()) history += "," + c.name;
  for (const auto& n : logged_names) history += "," + n;
  history += "\n";
  RankedCandidate best{INFINITY, INFINITY};
  for (const EvaluationRecord& r : summary.history) {
    const RankedCandidate here{r.cost, record_violation(r, cost.constraint_names.size())};
    if (r.index == 0 || ranks_before(here, best)) best = here;
    history += std::to_string(r.index) + "," + std::to_string(r.stage) + "," +
               settings.stages[static_cast<std::size_t>(r.stage)].algorithm + "," + number(r.cost) + "," +
               number(here.violation) + "," + number(best.cost);
    for (double v : space.values(r.decision)) history += "," + number(v);
    for (double v : r.objectives) history += "," + number(v);
    history += "\n";
  }

  write_file_atomic(out / "history.csv", history);
  write_file_atomic(out / "comparison.csv", comparison_csv);
  write_file_atomic(out / "tuned.json", doc.dump(2) + "\n");
  return {std::move(summary), status, std::move(doc), table};
}

}  // namespace smctune
