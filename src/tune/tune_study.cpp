#include "tune/tune_study.hpp"

#include <cmath>

#include "objectives/objective_catalog.hpp"

namespace smctune {
namespace {

CostSample cost_sample(const Evaluation& e) {
  CostSample s;
  s.cost = e.cost;
  s.objectives.push_back(static_cast<double>(e.failures));
  for (const auto& a : e.aggregated) s.objectives.push_back(a.mean);
  return s;
}

// The cost the tuner minimises: the weighted cost over the tuning set, plus the
// reach-time penalty when [tune] sets reach_time_max.
TuningCost tuning_cost(const TuneProblem& problem) {
  TuningCost cost;
  cost.objective_names = logged_objective_names();
  cost.evaluate = [&problem](const ControllerSpec& c) {
    CostSample sample = cost_sample(problem.tuning->evaluate(c, problem.settings.law));
    if (problem.reach_limit) sample.cost += problem.reach_limit->penalty(c.gains);
    return sample;
  };
  return cost;
}

TuneSummary run_search(const TuneProblem& problem, const TuningCost& cost, const TuneStudyOptions& options) {
  ProgressReporter progress(options.progress);
  TuneRunOptions run;
  run.seed = problem.seed;
  run.log = options.checkpoint;
  run.interrupt = options.interrupt;
  run.progress = &progress;
  TuneSummary summary = run_tuner(problem.space, cost, problem.settings, run);
  progress.finish(summary.interrupted ? "interrupted after " + std::to_string(summary.history.size()) +
                                            " evaluations; writing the best point so far"
                                      : "");
  return summary;
}

SetComparison compare_on(const std::shared_ptr<const Evaluator>& evaluator, const ControllerSpec& tuned,
                         const ControllerSpec& baseline, LawKind law) {
  SetComparison c;
  c.evaluator = evaluator;
  c.tuned = evaluator->evaluate(tuned, law);
  c.baseline = evaluator->evaluate(baseline, law);
  return c;
}

}  // namespace

TuneProblem TuneProblem::build(std::string study, std::uint64_t seed, const TuneSettings& settings,
                               const ControllerSpec& baseline, bool study_fixed_time, const EvaluationInputs& tuning,
                               const std::optional<EvaluationInputs>& heldout) {
  TuneProblem p;
  p.study = std::move(study);
  p.seed = seed;
  p.settings = settings;
  p.space = ParameterSpace::build(baseline, study_fixed_time, settings);
  p.tuning = std::make_shared<const Evaluator>(tuning);
  if (heldout) p.heldout = std::make_shared<const Evaluator>(*heldout);
  p.reach_limit = ReachTimeConstraint::from_settings(settings, p.space.fixed_time(), seed);
  return p;
}

std::vector<std::string> logged_objective_names() {
  std::vector<std::string> names = {"failures"};
  for (const auto& o : objective_catalog()) names.push_back("mean_" + std::string(o.name));
  return names;
}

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

double relative_improvement(double baseline, double tuned) {
  if (baseline == 0.0) return tuned == 0.0 ? 0.0 : (tuned > 0.0 ? -1.0 : 1.0);
  return (baseline - tuned) / std::abs(baseline);
}

TuneStudyResult tune_study(const TuneProblem& problem, const TuneStudyOptions& options) {
  // 1. Tune.
  const TuningCost cost = tuning_cost(problem);
  TuneStudyResult r;
  r.study = problem.study;
  r.seed = problem.seed;
  r.settings = problem.settings;
  r.space = problem.space;
  r.objective_names = cost.objective_names;
  r.summary = run_search(problem, cost, options);

  // 2. The tuned and the baseline gains on both sets.
  const LawKind law = problem.settings.law;
  r.tuned = problem.space.controller(r.summary.best_decision);
  const ControllerSpec& baseline = problem.space.baseline();
  r.tuning = compare_on(problem.tuning, r.tuned, baseline, law);
  if (problem.heldout) r.heldout = compare_on(problem.heldout, r.tuned, baseline, law);
  if (problem.reach_limit) {
    r.reach_time = problem.reach_limit->check(r.tuned.gains);
    r.baseline_reach_time = problem.reach_limit->check(baseline.gains);
  }
  return r;
}

}  // namespace smctune
