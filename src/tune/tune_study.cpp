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

nlohmann::json provenance_json(const TuneSummary& summary, const TuneStudyOptions& options, const Evaluator& tuning) {
  int major = 0, minor = 0, bugfix = 0;
  nlopt::version(major, minor, bugfix);
  const std::string commit = command_output("git rev-parse HEAD 2>/dev/null");
  const std::string dirty = command_output("git status --porcelain --untracked-files=no 2>/dev/null | head -1");
  return {{"wall_time_s", summary.wall_time},
          {"replayed_evaluations", summary.replayed},
          {"resumed", options.resume},
          {"threads", options.threads},
          {"backend", std::string(to_string(tuning.backend()))},
          {"batch_width", tuning.batch_width()},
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

struct ComparedMetric {
  std::string name;
  double baseline;
  double tuned;
};

std::vector<ComparedMetric> compared_metrics(const Evaluation& baseline, const Evaluation& tuned) {
  std::vector<ComparedMetric> rows = {{"cost", baseline.cost, tuned.cost}};
  for (const char* name : {"settling_time_x1", "settling_time_x3", "chattering_tv", "chattering_energy",
                           "overshoot_x1", "max_abs_u"}) {
    if (auto k = find_objective(name))
      rows.push_back({std::string("mean_") + name, baseline.aggregated[*k].mean, tuned.aggregated[*k].mean});
  }
  rows.push_back({"failures", static_cast<double>(baseline.failures), static_cast<double>(tuned.failures)});
  return rows;
}

// (baseline - tuned) / |baseline|; against a zero baseline (e.g. no failures) any
// positive tuned value reads as -1 (-100 %), never -inf, so no output holds a non-finite.
double relative_improvement(double baseline, double tuned) {
  if (baseline == 0.0) return tuned == 0.0 ? 0.0 : (tuned > 0.0 ? -1.0 : 1.0);
  return (baseline - tuned) / std::abs(baseline);
}

}  // namespace

TuneStudyResult tune_study(const Study& study, const TuneStudyOptions& options) {
  // 1. Validate everything before anything is written.
  const toml::table* section = study.document["tune"].as_table();
  const std::string origin = study.source.empty() ? std::string("study") : study.source.string();
  if (!section) throw StudyError(origin + ": key 'tune': rule `smctune tune` needs a [tune] section, got none");
  const TuneSettings settings = parse_tune_settings(*section, origin);
  const ParameterSpace space = ParameterSpace::build(study, settings);
  const Evaluator tuning(study, settings.scenario_set, options.backend);
  std::unique_ptr<Evaluator> heldout;
  if (!settings.heldout_set.empty())
    heldout = std::make_unique<Evaluator>(study, settings.heldout_set, options.backend);

  TuningCost cost;
  cost.objective_names = logged_objective_names();
  const LawKind law = settings.law;
  const std::optional<ReachTimeConstraint> reach_limit =
      ReachTimeConstraint::from_settings(settings, space.fixed_time(), study.seed);
  cost.evaluate = [&tuning, &reach_limit, law](const ControllerSpec& c) {
    CostSample sample = cost_sample(tuning.evaluate(c, law));
    if (reach_limit) sample.cost += reach_limit->penalty(c.gains);
    return sample;
  };

  // 2. Tune (the log is the first thing written).
  const std::filesystem::path out = options.out_dir;
  const std::uint64_t fingerprint = fnv1a64(options.fingerprint_text);
  EvaluationLog log(out / "evaluations.log", fingerprint, space.dimension(), cost.objective_names, options.resume);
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
  const ControllerSpec& baseline = space.baseline();
  const Evaluation tuned_tuning = tuning.evaluate(tuned, law);
  const Evaluation baseline_tuning = tuning.evaluate(baseline, law);
  std::optional<Evaluation> tuned_heldout, baseline_heldout;
  if (heldout) {
    tuned_heldout = heldout->evaluate(tuned, law);
    baseline_heldout = heldout->evaluate(baseline, law);
  }

  // 4. Outputs.
  nlohmann::json comparison = nlohmann::json::array();
  std::string comparison_csv = "set,metric,baseline,tuned,relative_improvement\n";
  std::string table;
  char line[256];
  std::snprintf(line, sizeof line, "%-10s %-24s %14s %14s %12s\n", "set", "metric", "baseline", "tuned", "improvement");
  table += line;
  const auto compare = [&](const std::string& set, const Evaluation& b, const Evaluation& t) {
    for (const ComparedMetric& m : compared_metrics(b, t)) {
      const double r = relative_improvement(m.baseline, m.tuned);
      comparison.push_back({{"set", set}, {"metric", m.name}, {"baseline", m.baseline}, {"tuned", m.tuned},
                            {"relative_improvement", r}});
      comparison_csv += set + "," + m.name + "," + number(m.baseline) + "," + number(m.tuned) + "," + number(r) + "\n";
      std::snprintf(line, sizeof line, "%-10s %-24s %14.6g %14.6g %+11.1f%%\n", set.c_str(), m.name.c_str(), m.baseline,
                    m.tuned, 100.0 * r);
      table += line;
    }
  };
  compare(tuning.scenario_set().name, baseline_tuning, tuned_tuning);
  if (heldout) compare(heldout->scenario_set().name, *baseline_heldout, *tuned_heldout);

  nlohmann::json stages = nlohmann::json::array();
  for (const StageSummary& s : summary.stages)
    stages.push_back({{"algorithm", s.algorithm},
                      {"local", s.local},
                      {"nlopt_seed", s.nlopt_seed},
                      {"evaluations", s.evaluations},
                      {"first_evaluation", s.first_evaluation},
                      {"best_cost", s.best_cost},
                      {"nlopt_result", s.nlopt_result},
                      {"termination", s.termination}});
  nlohmann::json searched = nlohmann::json::object();
  const auto values = space.values(summary.best_decision);
  for (std::size_t i = 0; i < values.size(); ++i) searched[space.coordinates()[i].name] = values[i];

  nlohmann::json doc = {{"study", study.name},
                        {"seed", study.seed},
                        {"law", to_string(law)},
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
                        {"comparison", comparison}};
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
  doc["provenance"] = provenance_json(summary, options, tuning);

  // history.csv
  std::string history = "evaluation,stage,algorithm,cost,best_cost";
  for (const auto& c : space.coordinates()) history += "," + c.name;
  for (const auto& n : cost.objective_names) history += "," + n;
  history += "\n";
  double best = INFINITY;
  for (const EvaluationRecord& r : summary.history) {
    best = std::min(best, r.cost);
    history += std::to_string(r.index) + "," + std::to_string(r.stage) + "," +
               settings.stages[static_cast<std::size_t>(r.stage)].algorithm + "," + number(r.cost) + "," + number(best);
    for (double v : space.values(r.decision)) history += "," + number(v);
    for (double v : r.objectives) history += "," + number(v);
    history += "\n";
  }

  write_file_atomic(out / "history.csv", history);
  write_file_atomic(out / "comparison.csv", comparison_csv);
  write_file_atomic(out / "tuned.json", doc.dump(2) + "\n");
  return {std::move(summary), std::move(doc), std::move(table)};
}

}  // namespace smctune
