#include "tune/tune_study.hpp"

#include <cmath>

#include "objectives/objective_catalog.hpp"
#include "sim/controller_parameters.hpp"
#include "tune/requirement_constraints.hpp"

namespace smctune {
namespace {

CostSample cost_sample(const Evaluation& e) {
  CostSample s;
  s.cost = e.cost;
  s.objectives.push_back(static_cast<double>(e.failures));
  for (const auto& a : e.aggregated) s.objectives.push_back(a.mean);
  return s;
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

// Both evaluations on one set, each checked against `limits`.
SetComparison compared(const std::shared_ptr<const Evaluator>& evaluator, std::string role, Evaluation tuned,
                       Evaluation baseline, const std::vector<ResolvedLimit>& limits) {
  SetComparison c;
  c.evaluator = evaluator;
  c.role = std::move(role);
  c.tuned = std::move(tuned);
  c.baseline = std::move(baseline);
  c.tuned_check = check_requirements(limits, c.tuned);
  c.baseline_check = check_requirements(limits, c.baseline);
  return c;
}

SetComparison compare_on(const std::shared_ptr<const Evaluator>& evaluator, std::string role, const ControllerSpec& tuned,
                         Evaluation baseline, const std::vector<ResolvedLimit>& limits, LawKind law) {
  return compared(evaluator, std::move(role), evaluator->evaluate(tuned, law), std::move(baseline), limits);
}

}  // namespace

TuneProblem TuneProblem::build(std::string study, std::uint64_t seed, const TuneSettings& settings,
                               const ControllerSpec& baseline, bool study_fixed_time, const EvaluationInputs& tuning,
                               const std::optional<EvaluationInputs>& heldout, const RequirementsSpec& requirements) {
  TuneProblem p;
  p.requirements = requirements;
  p.study = std::move(study);
  p.seed = seed;
  p.settings = settings;
  p.space = ParameterSpace::build(baseline, study_fixed_time, settings);
  p.tuning = std::make_shared<const Evaluator>(tuning);
  if (heldout) p.heldout = std::make_shared<const Evaluator>(*heldout);
  // The surrogate's training gains are part of the problem: drawn from the problem seed.
  p.reach_limit = ReachTimeConstraint::from_settings(settings, p.space.fixed_time(), tuning.seed);
  return p;
}

TuningCost tuning_cost(const TuneProblem& problem, const std::vector<ResolvedLimit>& limits) {
  TuningCost cost;
  cost.objective_names = logged_objective_names();
  cost.constraint_names = constraint_names(limits);
  const auto sample_of = [&problem, &limits](const ControllerSpec& c, const Evaluation& e) {
    CostSample sample = cost_sample(e);
    sample.constraints = constraint_values(limits, e);
    if (problem.reach_limit) sample.cost += problem.reach_limit->penalty(c.gains);
    return sample;
  };
  cost.evaluate = [&problem, sample_of](const ControllerSpec& c) {
    return sample_of(c, problem.tuning->evaluate(c, problem.settings.law));
  };
  // A generation at once: one pool of candidates x scenarios over threads and ranks
  // (Evaluator::evaluate_many). Should it throw, the tuner evaluates each candidate
  // alone, so that a failure is reported at its own evaluation.
  cost.evaluate_many = [&problem, sample_of](const std::vector<ControllerSpec>& cs) {
    const std::vector<Evaluation> es = problem.tuning->evaluate_many(cs, problem.settings.law);
    std::vector<CostOutcome> out(cs.size());
    for (std::size_t j = 0; j < cs.size(); ++j) out[j].sample = sample_of(cs[j], es[j]);
    return out;
  };
  return cost;
}

std::vector<ResolvedLimit> tuning_limits(const TuneProblem& problem) {
  if (problem.requirements.empty()) return {};
  const ControllerSpec baseline = problem.space.controller(problem.space.decision(problem.space.baseline()));
  const Evaluation e = problem.tuning->evaluate(baseline, problem.settings.law);
  return resolve_requirements(problem.requirements, &e);
}

std::vector<std::string> logged_objective_names() {
  std::vector<std::string> names = {"failures"};
  for (const auto& o : objective_catalog()) names.push_back("mean_" + std::string(o.name));
  return names;
}

std::vector<std::string> logged_names(const TuneProblem& problem) {
  std::vector<std::string> names = logged_objective_names();
  for (std::string& n : constraint_names(problem.requirements)) names.push_back(std::move(n));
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

std::string_view to_string(TuneStatus status) {
  switch (status) {
    case TuneStatus::unconstrained: return "unconstrained";
    case TuneStatus::feasible: return "feasible";
    case TuneStatus::infeasible: return "infeasible";
  }
  return "unconstrained";
}

TuneStudyResult tune_study(const TuneProblem& problem, const TuneStudyOptions& options) {
  // 0. The baseline (the search's start point) on both sets; requirement limits there.
  const LawKind law = problem.settings.law;
  const ControllerSpec baseline = problem.space.controller(problem.space.decision(problem.space.baseline()));
  Evaluation baseline_tuning = problem.tuning->evaluate(baseline, law);
  std::optional<Evaluation> baseline_heldout;
  if (problem.heldout) baseline_heldout = problem.heldout->evaluate(baseline, law);
  const std::vector<ResolvedLimit> tuning_limits = resolve_requirements(problem.requirements, &baseline_tuning);
  const std::vector<ResolvedLimit> heldout_limits =
      baseline_heldout ? resolve_requirements(problem.requirements, &*baseline_heldout) : std::vector<ResolvedLimit>{};

  // 1. Tune.
  const TuningCost cost = tuning_cost(problem, tuning_limits);
  TuneStudyResult r;
  r.study = problem.study;
  r.seed = problem.seed;
  r.settings = problem.settings;
  r.space = problem.space;
  r.objective_names = cost.objective_names;
  r.constraint_names = cost.constraint_names;
  r.summary = run_search(problem, cost, options);

  // 2. The tuned and the baseline gains on both sets.
  r.tuned = problem.space.controller(r.summary.best_decision);
  r.tuning = compare_on(problem.tuning, "tuning", r.tuned, std::move(baseline_tuning), tuning_limits, law);
  if (problem.heldout)
    r.heldout = compare_on(problem.heldout, "heldout", r.tuned, std::move(*baseline_heldout), heldout_limits, law);
  const auto moved = changed_velocity_estimator_keys(baseline, r.tuned);
  if (problem.heldout && !moved.empty()) {
    // The velocity estimator is software, tuned with the gains: the same held-out set and
    // rig with the baseline gains behind the tuned estimator separates the two, its
    // requirement limits resolved on that baseline (the tuned side: the held-out one's).
    ControllerSpec same_estimator = baseline;
    same_estimator.velocity = r.tuned.velocity;
    Evaluation behind_tuned = problem.heldout->evaluate(same_estimator, law);
    const std::vector<ResolvedLimit> limits = resolve_requirements(problem.requirements, &behind_tuned);
    r.heldout_same_estimator =
        compared(problem.heldout, "heldout_same_estimator", r.heldout->tuned, std::move(behind_tuned), limits);
    r.same_estimator_baseline = same_estimator;
    r.moved_estimator_keys.assign(moved.begin(), moved.end());
  }
  if (problem.heldout_ideal) {
    Evaluation baseline_ideal = problem.heldout_ideal->evaluate(baseline, law);
    const std::vector<ResolvedLimit> ideal_limits = resolve_requirements(problem.requirements, &baseline_ideal);
    r.heldout_ideal = compare_on(problem.heldout_ideal, "heldout_ideal", r.tuned, std::move(baseline_ideal), ideal_limits, law);
  }
  if (problem.robustness && !r.summary.interrupted)
    r.robustness = robustness_curves(*problem.robustness, r.tuned, baseline, law);
  r.status = problem.requirements.empty()  ? TuneStatus::unconstrained
             : r.tuning.tuned_check.feasible ? TuneStatus::feasible
                                             : TuneStatus::infeasible;
  if (problem.reach_limit) {
    r.reach_time = problem.reach_limit->check(r.tuned.gains);
    r.baseline_reach_time = problem.reach_limit->check(baseline.gains);
  }
  return r;
}

}  // namespace smctune
