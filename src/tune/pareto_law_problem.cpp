#include "tune/pareto_law_problem.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "tune/feasibility_ranking.hpp"
#include "tune/requirement_constraints.hpp"

namespace smctune {
namespace {

bool is_reaching_gain(const std::string& name) {
  static const char* const gains[] = {"k", "k1", "k2", "eps1", "eps2", "eps1_share", "alpha1", "alpha2",
                                      "beta1", "beta2", "r", "r1"};
  return std::any_of(std::begin(gains), std::end(gains), [&](const char* g) { return name == g; });
}

}  // namespace

bool law_uses_parameter(LawKind law, const std::string& name) {
  if (!is_reaching_gain(name)) return true;
  switch (law) {
    case LawKind::fprl: return name == "k" || name == "k2" || name == "r1";
    case LawKind::dprl: return name == "k1" || name == "k2" || name == "r" || name == "r1";
    case LawKind::pdprl: return name != "r" && name != "r1";
  }
  return false;
}

TuneSettings settings_for_law(const TuneSettings& tune, LawKind law) {
  TuneSettings s = tune;
  s.law = law;
  s.free.clear();
  s.fixed.clear();
  for (const auto& p : tune.free)
    if (law_uses_parameter(law, p.name)) s.free.push_back(p);
  for (const auto& p : tune.fixed)
    if (law_uses_parameter(law, p.name)) s.fixed.push_back(p);
  if (law != LawKind::pdprl) s.fixed_time.reset();
  s.reach_time_max.reset();
  return s;
}

ParetoSample sample_of(const ParetoLawProblem& problem, const Evaluation& evaluation) {
  ParetoSample s;
  s.objectives = {evaluation.aggregated[problem.speed].mean, evaluation.aggregated[problem.chattering].mean};
  s.g = constraint_values(problem.limits, evaluation);
  for (double& g : s.g)
    if (!std::isfinite(g)) g = problem.settings.nonfinite_cost;
  for (double& f : s.objectives)
    if (!std::isfinite(f)) f = problem.settings.nonfinite_cost;
  for (double g : s.g) s.violation += std::max(0.0, g);
  return s;
}

ParetoSample evaluate_point(const ParetoLawProblem& problem, const ControllerSpec& controller) {
  if (problem.evaluate) return problem.evaluate(controller);
  return sample_of(problem, problem.tuning->evaluate(controller, problem.law));
}

ParetoRunLog::ParetoRunLog(const ParetoLawProblem& problem, EvaluationCheckpoint* log, long budget,
                           const std::atomic<bool>* interrupt)
    : problem_(problem), log_(log), budget_(budget), interrupt_(interrupt) {}

const ParetoSample& ParetoRunLog::evaluate(std::span<const double> y) {
  const std::vector<double> decision(y.begin(), y.end());
  // A SIGINT stops the run at the next point not evaluated yet: a generation evaluated
  // together (prefetch) is the evaluation in progress, and is logged whole.
  if (interrupted() && !prefetched_.contains(GenerationReplay::key_of(decision))) throw RunStopped("interrupted");
  if (left() <= 0) throw RunStopped("evaluation budget");
  const long index = static_cast<long>(samples_.size());
  ParetoSample s;
  const auto* replay = log_ && index < static_cast<long>(log_->replay().size()) ? &log_->replay()[static_cast<std::size_t>(index)]
                                                                              : nullptr;
  if (replay) {
    bool same = replay->decision.size() == decision.size() && replay->stage == 0;
    for (std::size_t i = 0; same && i < decision.size(); ++i)
      same = std::bit_cast<std::uint64_t>(replay->decision[i]) == std::bit_cast<std::uint64_t>(decision[i]);
    if (!same || replay->objectives.size() != 2 + problem_.limits.size())
      throw std::runtime_error("--resume: evaluation " + std::to_string(index) +
                               " asks for a point the log does not hold there (a different build?); start without --resume");
    s.objectives = {replay->objectives[0], replay->objectives[1]};
    s.g.assign(replay->objectives.begin() + 2, replay->objectives.end());
    for (double g : s.g) s.violation += std::max(0.0, g);
  } else if (const auto it = prefetched_.find(GenerationReplay::key_of(decision)); it != prefetched_.end()) {
    // kept for the run: a point asked for twice takes it twice
    if (it->second.error) std::rethrow_exception(it->second.error);
    s = it->second.sample;
  } else {
    s = evaluate_point(problem_, problem_.space.controller(decision));
  }
  s.index = index;
  s.decision = decision;
  if (log_ && !replay) {
    EvaluationRecord r;
    r.index = index;
    r.stage = 0;
    r.decision = decision;
    r.cost = feasibility_first_value({s.objectives[0] / problem_.reference[0], s.violation});
    r.objectives = {s.objectives[0], s.objectives[1]};
    r.objectives.insert(r.objectives.end(), s.g.begin(), s.g.end());
    log_->append(r);
  }
  samples_.push_back(std::move(s));
  return samples_.back();
}

void ParetoRunLog::prefetch(const std::vector<std::vector<double>>& points) {
  std::vector<Prefetched> slots(points.size());
  const auto one = [&](std::size_t i) {
    try {
      slots[i].sample = evaluate_point(problem_, problem_.space.controller(points[i]));
    } catch (...) {
      slots[i].error = std::current_exception();
    }
  };
  try {
    std::vector<ControllerSpec> controllers;
    for (const std::vector<double>& y : points) controllers.push_back(problem_.space.controller(y));
    if (problem_.evaluate) {
      // a test's function: plain threads over the points
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 1), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) one(i);
      });
    } else {
      const std::vector<Evaluation> es = problem_.tuning->evaluate_many(controllers, problem_.law);
      for (std::size_t i = 0; i < points.size(); ++i) slots[i].sample = sample_of(problem_, es[i]);
    }
  } catch (...) {
    // each point again alone, so that a failure is thrown by its own evaluation
    for (std::size_t i = 0; i < points.size(); ++i) one(i);
  }
  for (std::size_t i = 0; i < points.size(); ++i) prefetched_[GenerationReplay::key_of(points[i])] = std::move(slots[i]);
}

void ParetoRunLog::adopt(ParetoSample sample) {
  sample.index = static_cast<long>(samples_.size());
  samples_.push_back(std::move(sample));
}

std::vector<std::string> pareto_logged_names(const std::string& speed, const std::string& chattering,
                                             const std::vector<std::string>& constraint_names) {
  std::vector<std::string> names = {"mean_" + speed, "mean_" + chattering};
  names.insert(names.end(), constraint_names.begin(), constraint_names.end());
  return names;
}

}  // namespace smctune
