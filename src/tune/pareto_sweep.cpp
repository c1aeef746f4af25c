#include "tune/pareto_sweep.hpp"

#include <algorithm>
#include <cstdio>

#include "objectives/objective_catalog.hpp"

namespace smctune {

EvaluationInputs weighted_inputs(const EvaluationInputs& inputs, const ParetoSettings& settings, double w) {
  EvaluationInputs weighted = inputs;
  const auto term = [](const std::string& name, double weight) {
    return CostTerm{*find_objective(name), weight, Aggregate{}, 1.0, true};
  };
  std::vector<std::pair<std::string, double>> terms = {{settings.speed, w}, {settings.chattering, 1.0 - w}};
  std::sort(terms.begin(), terms.end());  // a study's [objective.terms] are read in name order
  weighted.objective.cost.terms.clear();
  for (const auto& [name, weight] : terms) weighted.objective.cost.terms.push_back(term(name, weight));
  return weighted;
}

std::vector<std::size_t> non_dominated(const std::vector<std::pair<double, double>>& points) {
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < points.size(); ++i) {
    bool dominated = false;
    for (std::size_t j = 0; j < points.size() && !dominated; ++j) {
      if (j == i) continue;
      const auto& a = points[j];
      const auto& b = points[i];
      dominated = a.first <= b.first && a.second <= b.second && (a.first < b.first || a.second < b.second);
    }
    if (!dominated) front.push_back(i);
  }
  return front;
}

ParetoResult pareto_sweep(const ParetoProblem& problem, const TuneStudyOptions& options, const ParetoHooks& hooks) {
  const ParetoSettings& settings = problem.settings;
  const std::size_t speed = *find_objective(settings.speed);
  const std::size_t chattering = *find_objective(settings.chattering);
  ParetoResult result;
  result.study = problem.study;
  result.seed = problem.seed;
  result.speed = settings.speed;
  result.chattering = settings.chattering;
  std::vector<std::pair<double, double>> coords;
  for (std::size_t i = 0; i < settings.weights.size(); ++i) {
    const double w = settings.weights[i];
    char dir[32];
    std::snprintf(dir, sizeof dir, "w_%02zu", i);
    std::optional<EvaluationInputs> heldout;
    if (problem.heldout) heldout = weighted_inputs(*problem.heldout, settings, w);
    const TuneProblem tune = TuneProblem::build(problem.study, problem.seed, problem.tune, problem.baseline,
                                                problem.study_fixed_time, weighted_inputs(problem.tuning, settings, w),
                                                heldout);
    TuneStudyOptions o = options;
    if (hooks.checkpoint) o.checkpoint = hooks.checkpoint(i, w, dir);
    const TuneStudyResult r = tune_study(tune, o);
    if (hooks.point_done) hooks.point_done(i, dir, r);

    ParetoPoint p;
    p.weight = w;
    p.directory = dir;
    p.speed = r.tuning.tuned.aggregated[speed].mean;
    p.chattering = r.tuning.tuned.aggregated[chattering].mean;
    if (r.heldout) {
      p.heldout_speed = r.heldout->tuned.aggregated[speed].mean;
      p.heldout_chattering = r.heldout->tuned.aggregated[chattering].mean;
    }
    p.gains = r.tuned;
    p.termination = r.summary.termination;
    coords.emplace_back(p.speed, p.chattering);
    if (i == 0) {
      result.baseline_speed = r.tuning.baseline.aggregated[speed].mean;
      result.baseline_chattering = r.tuning.baseline.aggregated[chattering].mean;
    }
    result.points.push_back(std::move(p));
  }
  for (std::size_t i : non_dominated(coords)) result.points[i].non_dominated = true;
  return result;
}

}  // namespace smctune
