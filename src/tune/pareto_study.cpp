#include "tune/pareto_study.hpp"

#include <algorithm>
#include <map>
#include <memory>
#include <numeric>

#include "objectives/objective_catalog.hpp"
#include "tune/pareto_front.hpp"
#include "tune/pareto_methods.hpp"
#include "tune/requirement_constraints.hpp"

namespace smctune {
namespace {

HeldoutValues heldout_values(const Evaluation& e, const std::vector<ResolvedLimit>& limits, std::size_t speed,
                             std::size_t chattering) {
  HeldoutValues h;
  h.objectives = {e.aggregated[speed].mean, e.aggregated[chattering].mean};
  h.g = constraint_values(limits, e);
  for (double g : h.g) h.violation += std::max(0.0, g);
  return h;
}

std::vector<ObjectivePair> objectives_of(const std::vector<ParetoSample>& samples, const std::vector<std::size_t>& idx) {
  std::vector<ObjectivePair> out;
  for (std::size_t i : idx) out.push_back(samples[i].objectives);
  return out;
}

// Hypervolume of the feasible points among the first `count` samples.
double prefix_hypervolume(const std::vector<ParetoSample>& samples, std::size_t count, const ObjectivePair& reference) {
  std::vector<ObjectivePair> feasible;
  for (std::size_t i = 0; i < count; ++i)
    if (samples[i].feasible()) feasible.push_back(samples[i].objectives);
  std::vector<ObjectivePair> front;
  for (std::size_t i : non_dominated(feasible)) front.push_back(feasible[i]);
  return normalised_hypervolume(front, reference);
}

}  // namespace

std::string_view to_string(VerdictOutcome outcome) {
  switch (outcome) {
    case VerdictOutcome::supported: return "supported";
    case VerdictOutcome::refuted: return "refuted";
    case VerdictOutcome::mixed: return "mixed";
    case VerdictOutcome::not_assessed: return "not assessed";
  }
  return "not assessed";
}

ParetoVerdict pareto_verdict(const std::vector<LawKind>& laws, const std::vector<double>& hypervolumes,
                             const std::vector<std::vector<double>>& share, const std::vector<FrontSegment>& segments) {
  ParetoVerdict v;
  const auto it = std::find(laws.begin(), laws.end(), LawKind::pdprl);
  if (it == laws.end() || laws.size() < 2) return v;
  const std::size_t p = static_cast<std::size_t>(it - laws.begin());
  bool beats_all = true, beaten = false;
  for (std::size_t j = 0; j < laws.size(); ++j) {
    if (j == p) continue;
    const bool pdprl_beats = hypervolumes[p] > hypervolumes[j] && share[j][p] > share[p][j];
    const bool other_beats = hypervolumes[j] > hypervolumes[p] && share[p][j] > share[j][p];
    beats_all = beats_all && pdprl_beats;
    beaten = beaten || other_beats;
    v.against.push_back({laws[j], hypervolumes[p], hypervolumes[j], share[j][p], share[p][j]});
  }
  v.outcome = beats_all ? VerdictOutcome::supported : beaten ? VerdictOutcome::refuted : VerdictOutcome::mixed;
  v.segments = segments;
  return v;
}

namespace {

// 0. The per-law problems over the tuning set's evaluator (refusals happen here).
std::vector<ParetoLawProblem> law_problems_of(const ParetoProblem& problem, const std::shared_ptr<const Evaluator>& tuning,
                                              std::size_t speed, std::size_t chattering) {
  std::vector<ParetoLawProblem> law_problems;
  for (LawKind law : problem.settings.laws) {
    ParetoLawProblem lp;
    lp.law = law;
    lp.settings = settings_for_law(problem.tune, law);
    lp.space = ParameterSpace::build(problem.baseline, problem.study_fixed_time, lp.settings);
    lp.tuning = tuning;
    lp.speed = speed;
    lp.chattering = chattering;
    lp.reference = *problem.settings.reference;
    law_problems.push_back(std::move(lp));
  }
  return law_problems;
}

// 1. Limits against the paper's PDPRL gains (as the PDPRL space represents them, so that
//    they meet every "baseline" limit exactly, as in `tune`), on each set.
void resolve_limits(const ParetoProblem& problem, const Evaluator& tuning, const Evaluator* heldout, ParetoResult& result) {
  const ParameterSpace pdprl_space =
      ParameterSpace::build(problem.baseline, problem.study_fixed_time, settings_for_law(problem.tune, LawKind::pdprl));
  const ControllerSpec paper_pdprl = pdprl_space.controller(pdprl_space.decision(pdprl_space.baseline()));
  const Evaluation paper_tuning = tuning.evaluate(paper_pdprl, LawKind::pdprl);
  result.limits = resolve_requirements(problem.requirements, &paper_tuning);
  if (heldout) {
    const Evaluation paper_heldout = heldout->evaluate(paper_pdprl, LawKind::pdprl);
    result.heldout_limits = resolve_requirements(problem.requirements, &paper_heldout);
  }
  for (const auto& l : result.limits) result.limit_labels.push_back(l.label());
}

// A run's feasible non-dominated points (objective order, then sample order), their
// hypervolume and knee, and the hypervolume curve over the samples.
void finish_run(ParetoRun& run, const ParetoLawProblem& lp, long budget, const ObjectivePair& reference) {
  std::vector<std::size_t> feasible;
  for (std::size_t i = 0; i < run.samples.size(); ++i)
    if (run.samples[i].feasible()) feasible.push_back(i);
  run.feasible = static_cast<long>(feasible.size());
  std::vector<std::size_t> front;
  for (std::size_t k : non_dominated(objectives_of(run.samples, feasible))) front.push_back(feasible[k]);
  std::sort(front.begin(), front.end(), [&](std::size_t a, std::size_t b) {
    return run.samples[a].objectives < run.samples[b].objectives || (run.samples[a].objectives == run.samples[b].objectives && a < b);
  });
  for (std::size_t i : front) {
    ParetoFrontPoint fp;
    fp.sample = i;
    fp.gains = lp.space.controller(run.samples[i].decision);
    run.front.push_back(std::move(fp));
  }
  const auto objs = objectives_of(run.samples, front);
  run.hypervolume = normalised_hypervolume(objs, reference);
  if (!run.front.empty()) run.front[knee_index(objs, reference)].knee = true;
  const long step = std::max(1L, budget / 50);
  for (long k = step; k < static_cast<long>(run.samples.size()); k += step)
    run.curve.push_back({k, prefix_hypervolume(run.samples, static_cast<std::size_t>(k), reference)});
  run.curve.push_back({static_cast<long>(run.samples.size()), run.hypervolume});
}

// 2. One method on one law's problem: its samples (logged through the hooks' checkpoint),
//    then finish_run.
ParetoRun run_method(const ParetoProblem& problem, const ParetoLawProblem& lp, ParetoMethod method,
                     const std::vector<ResolvedLimit>& limits, const std::vector<std::string>& logged,
                     const std::atomic<bool>* interrupt, const ParetoHooks& hooks) {
  const ParetoSettings& settings = problem.settings;
  ParetoRun run;
  run.law = lp.law;
  run.method = method;
  run.seed = pareto_run_seed(problem.seed, lp.law, method);
  for (const auto& c : lp.space.coordinates()) run.parameters.push_back(c.name);
  std::vector<std::string> names = logged;
  if (method == ParetoMethod::epsilon) {
    // With a margin the solves log the unshifted g_i (the columns above, as for every
    // method), then the shifted constraints the optimiser saw (tune/pareto_methods.hpp).
    if (settings.epsilon_margin > 0.0)
      for (const std::string& n : constraint_names(limits)) names.push_back(n + "_with_margin");
    names.push_back("g_epsilon");
  }
  EvaluationCheckpoint* log = hooks.checkpoint ? hooks.checkpoint(lp.law, method, lp.space.dimension(), names) : nullptr;
  const bool evolutionary = method == ParetoMethod::nsga2 || method == ParetoMethod::moead;
  ParetoRunLog archive(lp, evolutionary ? log : nullptr, settings.budget, interrupt);
  run_pareto_method(method, settings, run.seed, archive, log);
  if (log) log->sync();
  run.samples = archive.samples();
  finish_run(run, lp, settings.budget, *settings.reference);
  return run;
}

// 3. A law's front over its methods' fronts, and the paper's point of that law.
LawFront law_front(const ParetoLawProblem& lp, ParetoResult& result, const Evaluator& tuning, const Evaluator* heldout) {
  const ObjectivePair& reference = lp.reference;
  LawFront lf;
  lf.law = lp.law;
  std::vector<LawFront::Member> members;
  std::vector<ObjectivePair> objs;
  for (std::size_t r = 0; r < result.runs.size(); ++r) {
    if (result.runs[r].law != lp.law) continue;
    for (std::size_t k = 0; k < result.runs[r].front.size(); ++k) {
      members.push_back({r, k});
      objs.push_back(result.runs[r].samples[result.runs[r].front[k].sample].objectives);
    }
  }
  const auto nd = non_dominated(objs);
  std::vector<ObjectivePair> front_objs;
  for (std::size_t i : nd) {
    lf.points.push_back(members[i]);
    result.runs[members[i].run].front[members[i].point].on_law_front = true;
  }
  const auto objective = [&](const LawFront::Member& m) {
    return result.runs[m.run].samples[result.runs[m.run].front[m.point].sample].objectives;
  };
  std::stable_sort(lf.points.begin(), lf.points.end(),
                   [&](const auto& a, const auto& b) { return objective(a) < objective(b); });
  for (const auto& m : lf.points) front_objs.push_back(objective(m));
  lf.hypervolume = normalised_hypervolume(front_objs, reference);
  if (!front_objs.empty()) lf.knee = knee_index(front_objs, reference);
  // The paper's gains of this law, as its space represents them (every search's start).
  lf.paper.gains = lp.space.controller(lp.space.decision(lp.space.baseline()));
  const ParetoSample ps = sample_of(lp, tuning.evaluate(lf.paper.gains, lp.law));
  lf.paper.objectives = ps.objectives;
  lf.paper.g = ps.g;
  lf.paper.violation = ps.violation;
  if (heldout)
    lf.paper.heldout = heldout_values(heldout->evaluate(lf.paper.gains, lp.law), result.heldout_limits, lp.speed, lp.chattering);
  return lf;
}

// 4. The held-out set for every front point (each distinct gain vector once).
void heldout_for_fronts(ParetoResult& result, const Evaluator& heldout, std::size_t speed, std::size_t chattering) {
  std::map<std::pair<int, std::vector<double>>, HeldoutValues> seen;
  for (ParetoRun& run : result.runs)
    for (ParetoFrontPoint& fp : run.front) {
      const auto key = std::make_pair(static_cast<int>(run.law), run.samples[fp.sample].decision);
      auto found = seen.find(key);
      if (found == seen.end())
        found = seen.emplace(key, heldout_values(heldout.evaluate(fp.gains, run.law), result.heldout_limits, speed, chattering)).first;
      fp.heldout = found->second;
    }
}

// 5. Dominance shares between the laws' fronts, the segments of the combined front, the verdict.
void compare_laws(ParetoResult& result) {
  const std::size_t L = result.laws.size();
  std::vector<std::vector<ObjectivePair>> fronts(L);
  std::vector<double> hv(L);
  for (std::size_t i = 0; i < L; ++i) {
    for (const auto& m : result.laws[i].points)
      fronts[i].push_back(result.runs[m.run].samples[result.runs[m.run].front[m.point].sample].objectives);
    hv[i] = result.laws[i].hypervolume;
  }
  result.dominated_share.assign(L, std::vector<double>(L, 0.0));
  for (std::size_t i = 0; i < L; ++i)
    for (std::size_t j = 0; j < L; ++j)
      if (i != j) result.dominated_share[i][j] = dominated_share(fronts[i], fronts[j]);
  std::vector<ObjectivePair> all;
  std::vector<std::size_t> owner;
  for (std::size_t i = 0; i < L; ++i)
    for (const auto& o : fronts[i]) {
      all.push_back(o);
      owner.push_back(i);
    }
  auto nd = non_dominated(all);
  std::stable_sort(nd.begin(), nd.end(), [&](std::size_t a, std::size_t b) { return all[a] < all[b]; });
  for (std::size_t i : nd) {
    const LawKind law = result.laws[owner[i]].law;
    if (result.segments.empty() || result.segments.back().law != law)
      result.segments.push_back({law, all[i][0], all[i][0], 0});
    result.segments.back().speed_to = all[i][0];
    ++result.segments.back().points;
  }
  result.verdict = pareto_verdict(result.settings.laws, hv, result.dominated_share, result.segments);
}

}  // namespace

ParetoResult pareto_study(const ParetoProblem& problem, const std::atomic<bool>* interrupt, const ParetoHooks& hooks) {
  const ParetoSettings& settings = problem.settings;
  const std::size_t speed = *find_objective(settings.speed);
  const std::size_t chattering = *find_objective(settings.chattering);
  const auto tuning = std::make_shared<const Evaluator>(problem.tuning);
  std::shared_ptr<const Evaluator> heldout;
  if (problem.heldout) heldout = std::make_shared<const Evaluator>(*problem.heldout);
  std::vector<ParetoLawProblem> law_problems = law_problems_of(problem, tuning, speed, chattering);

  ParetoResult result;
  result.study = problem.study;
  result.seed = problem.seed;
  result.settings = settings;
  result.has_heldout = heldout != nullptr;
  result.backend = tuning->backend();
  result.batch_width = tuning->batch_width();
  resolve_limits(problem, *tuning, heldout.get(), result);
  for (auto& lp : law_problems) lp.limits = result.limits;
  const std::vector<std::string> logged = pareto_logged_names(settings.speed, settings.chattering, constraint_names(result.limits));

  for (const ParetoLawProblem& lp : law_problems) {
    for (ParetoMethod method : settings.methods) {
      ParetoRun run = run_method(problem, lp, method, result.limits, logged, interrupt, hooks);
      if (interrupt && interrupt->load()) result.interrupted = true;
      if (hooks.run_done) hooks.run_done(run);
      result.runs.push_back(std::move(run));
      if (result.interrupted) break;
    }
    if (result.interrupted) break;
  }
  for (const ParetoLawProblem& lp : law_problems) result.laws.push_back(law_front(lp, result, *tuning, heldout.get()));
  if (heldout) heldout_for_fronts(result, *heldout, speed, chattering);
  compare_laws(result);
  return result;
}

}  // namespace smctune
