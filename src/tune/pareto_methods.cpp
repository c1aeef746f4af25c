#include "tune/pareto_methods.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/moead.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include "tune/generation_replay.hpp"
#include "tune/pagmo_problem.hpp"
#include "tune/pareto_front.hpp"
#include "tune/requirement_constraints.hpp"
#include "tune/tuner.hpp"
#include "util/seed_mixing.hpp"

namespace smctune {
namespace {

// The part of a run's log that one NLopt sub-run (an epsilon solve, a weight) owns: its
// records from `offset` on, re-indexed from 0 (NLopt replays them in order).
class SliceCheckpoint final : public EvaluationCheckpoint {
 public:
  SliceCheckpoint(EvaluationCheckpoint& base, long offset) : base_(base), offset_(offset) {
    for (std::size_t i = static_cast<std::size_t>(offset); i < base.replay().size(); ++i) {
      EvaluationRecord r = base.replay()[i];
      r.index -= offset;
      replay_.push_back(std::move(r));
    }
  }
  const std::vector<EvaluationRecord>& replay() const override { return replay_; }
  void append(const EvaluationRecord& record) override {
    EvaluationRecord r = record;
    r.index += offset_;
    base_.append(r);
  }
  void sync() override { base_.sync(); }

 private:
  EvaluationCheckpoint& base_;
  long offset_;
  std::vector<EvaluationRecord> replay_;
};

unsigned pagmo_seed(std::uint64_t seed) { return static_cast<unsigned>(splitmix64(seed) >> 32); }

// NSGA-II draws each generation's offspring from the parents alone, so whole generations
// are evaluated together (tune/generation_replay.hpp); MOEA/D replaces its population one
// child at a time, each chosen from the ones before: after its first population it is
// evaluated point by point. Either way the run is the sequential one, bit for bit.
void run_evolutionary(ParetoMethod method, const ParetoSettings& settings, std::uint64_t seed, ParetoRunLog& run) {
  const ParetoLawProblem& p = run.problem();
  const std::size_t n = p.space.dimension();
  const auto size = static_cast<unsigned>(settings.population);
  // What the budget leaves after the first population (which stops the run when it is less).
  const long after_population = std::max(0L, run.left() - static_cast<long>(size));
  const auto generations = static_cast<unsigned>((after_population + size - 1) / size);
  const bool generational = method == ParetoMethod::nsga2;
  GenerationReplay replay(
      2, [&run](const pagmo::vector_double& y) { return bi_objective_fitness(run, y); },
      [&run](const std::vector<pagmo::vector_double>& points) { run.prefetch(points); },
      [&run, size, generational](std::size_t k) -> std::size_t {
        if (run.replaying() || run.interrupted() || run.left() <= 0) return 1;
        const std::size_t in_generation = !generational && k >= size ? 1 : size - k % size;
        return std::min(in_generation, static_cast<std::size_t>(run.left()));
      });
  try {
    replay.run([&] {
      pagmo::problem prob{BiObjectiveUdp{&replay, n}};
      pagmo::population pop{prob, 0u, pagmo_seed(seed)};
      // The paper's gains first, then points drawn from the run's own stream in the cube of
      // half-width 0.15 (unit-box units) around them: the requirements' limits are set by
      // those gains, so the feasible set is a thin region about them, and points drawn
      // anywhere in the box are nearly all infeasible (measured: more feasible points and a
      // larger hypervolume than half of the population drawn in the whole box).
      const std::vector<double> paper = p.space.decision(p.space.baseline());
      pop.push_back(paper);
      SplitMix64 draw{stream_seed(seed, 0x706f70, n)};
      for (unsigned i = 1; i < size; ++i) {
        pagmo::vector_double y(n);
        for (std::size_t k = 0; k < n; ++k)
          y[k] = std::clamp(paper[k] + 0.3 * (draw.uniform() - 0.5), 0.0, 1.0);
        pop.push_back(y);
      }
      if (method == ParetoMethod::nsga2) {
        pagmo::algorithm algo{pagmo::nsga2(generations, 0.95, 15.0, 1.0 / static_cast<double>(n), 20.0, pagmo_seed(seed + 1))};
        pop = algo.evolve(pop);
      } else {
        const auto neighbours = static_cast<pagmo::population::size_type>(std::min(20u, size - 1));
        pagmo::algorithm algo{pagmo::moead(generations, "grid", "tchebycheff", neighbours, 1.0, 0.5, 20.0, 0.9, 2u, true,
                                           pagmo_seed(seed + 1))};
        pop = algo.evolve(pop);
      }
    });
  } catch (const RunStopped&) {
    // the budget is spent (or SIGINT): the archive holds every evaluation
  }
}

// One NLopt sub-run of `settings` from `start` (empty: the paper's gains), its
// evaluations added to the archive; returns its best decision (feasibility first).
std::vector<double> run_nlopt(ParetoRunLog& run, EvaluationCheckpoint* log, const TuneSettings& settings,
                              const TuningCost& cost, std::uint64_t seed, const std::vector<double>& start) {
  const ParetoLawProblem& p = run.problem();
  std::optional<SliceCheckpoint> slice;
  if (log) slice.emplace(*log, static_cast<long>(run.samples().size()));
  TuneRunOptions options;
  options.seed = seed;
  options.log = slice ? &*slice : nullptr;
  options.start = start;
  options.interrupt = run.interrupt_flag();
  const TuneSummary summary = run_tuner(p.space, cost, settings, options);
  const std::size_t m = p.limits.size();
  for (const EvaluationRecord& r : summary.history) {
    ParetoSample s;
    s.decision = r.decision;
    s.objectives = {r.objectives[0], r.objectives[1]};
    s.g.assign(r.objectives.begin() + 2, r.objectives.begin() + 2 + static_cast<long>(m));
    for (double g : s.g) s.violation += std::max(0.0, g);
    run.adopt(std::move(s));
  }
  return summary.best_decision;
}

// The tuning cost of a sub-run: `scalar` of the sample as J, the requirements (and, when
// eps > 0, the chattering limit (c - eps) / eps; -1 for eps = inf) as constraints. With
// margin m > 0 the optimiser sees g_i + m <= 0 for each requirement (scaled by its limit,
// so m = 0.01 asks for 1 % inside every limit): COBYLA approaches a constraint boundary
// from both sides and, with the limits set by the paper's gains, would otherwise end its
// solves a hair outside them. The unshifted g_i are logged as extra objectives, and the
// archive judges feasibility by them.
TuningCost sub_run_cost(const ParetoLawProblem& p, std::function<double(const ParetoSample&)> scalar,
                        std::optional<double> eps, double margin = 0.0) {
  TuningCost cost;
  cost.objective_names = {"speed", "chattering"};
  cost.constraint_names = constraint_names(p.limits);
  if (margin > 0.0)  // the unshifted requirement values first (what the archive judges)
    for (const std::string& name : cost.constraint_names) cost.objective_names.push_back(name);
  for (std::string& name : cost.constraint_names) name += margin > 0.0 ? "_with_margin" : "";
  if (eps) cost.constraint_names.push_back("g_epsilon");
  cost.evaluate = [&p, scalar = std::move(scalar), eps, margin](const ControllerSpec& c) {
    const ParetoSample s = evaluate_point(p, c);
    CostSample out;
    out.cost = scalar(s);
    out.objectives = {s.objectives[0], s.objectives[1]};
    out.constraints = s.g;
    if (margin > 0.0) {
      out.objectives.insert(out.objectives.end(), s.g.begin(), s.g.end());
      for (double& g : out.constraints) g += margin;
    }
    if (eps) out.constraints.push_back(std::isfinite(*eps) ? (s.objectives[1] - *eps) / *eps : -1.0);
    return out;
  };
  return cost;
}

// The study's [tune] pipeline with its stage caps scaled to `budget` evaluations in
// total (each stage keeps its share of the pipeline, at least 1; the last takes the rest).
TuneSettings scaled_pipeline(const TuneSettings& base, long budget) {
  TuneSettings s = base;
  s.max_time = 0.0;
  const long pipeline = std::max(1L, base.total_evaluation_budget());
  long used = 0;
  for (std::size_t k = 0; k < s.stages.size(); ++k) {
    const long cap = k + 1 == s.stages.size() ? budget - used
                                              : std::max(1L, base.stages[k].max_evaluations * budget / pipeline);
    s.stages[k].max_evaluations = std::max(1L, cap);
    used += s.stages[k].max_evaluations;
  }
  return s;
}

std::uint64_t solve_seed(std::uint64_t seed, std::size_t solve) { return stream_seed(seed, 0x736f6c7665, solve); }

void run_epsilon(const ParetoSettings& settings, std::uint64_t seed, ParetoRunLog& run, EvaluationCheckpoint* log) {
  const ParetoLawProblem& p = run.problem();
  const long shares = 8 + settings.epsilon_points;
  const long share = std::max(1L, run.left() / shares);
  const ObjectivePair r = p.reference;
  const double inf = std::numeric_limits<double>::infinity();
  const auto speed = [r](const ParetoSample& s) { return s.objectives[0] / r[0]; };
  const auto calm = [r](const ParetoSample& s) { return s.objectives[1] / r[1]; };
  const double margin = settings.epsilon_margin;
  std::size_t solve = 0;
  // Anchors.
  run_nlopt(run, log, scaled_pipeline(p.settings, std::min(4 * share, run.left())),
            sub_run_cost(p, speed, inf, margin), solve_seed(seed, solve++), {});
  if (run.left() <= 0 || run.interrupted()) return;
  run_nlopt(run, log, scaled_pipeline(p.settings, std::min(4 * share, run.left())),
            sub_run_cost(p, calm, inf, margin), solve_seed(seed, solve++), {});
  // The ends of the front found so far (feasible archive points): the fastest point (of
  // those, the calmest) and the calmest chattering. No feasible point: the anchors' ends
  // whatever their violation.
  std::vector<ObjectivePair> objs;
  std::vector<std::size_t> where;
  for (std::size_t i = 0; i < run.samples().size(); ++i)
    if (run.samples()[i].feasible()) {
      objs.push_back(run.samples()[i].objectives);
      where.push_back(i);
    }
  if (objs.empty())
    for (std::size_t i = 0; i < run.samples().size(); ++i) {
      objs.push_back(run.samples()[i].objectives);
      where.push_back(i);
    }
  const auto front = non_dominated(objs);
  std::size_t fastest = front.front(), calmest = front.front();
  for (std::size_t k : front) {
    if (objs[k] < objs[fastest]) fastest = k;
    if (objs[k][1] < objs[calmest][1]) calmest = k;
  }
  // "Fastest" within 1 % of the front's speed span: a front that turns vertical at its
  // fast end (speed barely better, chattering much worse) would otherwise spend the
  // epsilon levels on that wall.
  const double span = objs[calmest][0] - objs[fastest][0];
  for (std::size_t k : front)
    if (objs[k][0] <= objs[fastest][0] + 0.01 * span && objs[k][1] < objs[fastest][1]) fastest = k;
  const double c_fast = objs[fastest][1];
  double c_calm = objs[calmest][1];
  // A degenerate range (no feasible point calmer than the fastest, e.g. the calm anchor
  // met the requirements nowhere): the levels reach down to the calmest point evaluated,
  // feasible or not, and each solve works towards feasibility at its level.
  if (!(c_calm < 0.99 * c_fast))
    for (const ParetoSample& s : run.samples()) c_calm = std::min(c_calm, s.objectives[1]);
  std::vector<double> start = run.samples()[where[fastest]].decision;
  // The constrained solves, from the fast end towards the calm end, each from the best
  // point known for its level: the fastest feasible archive point with chattering
  // <= eps_j (none: the previous solve's best point).
  const int E = settings.epsilon_points;
  for (int j = 1; j <= E && run.left() > 0 && !run.interrupted(); ++j) {
    const double eps = c_fast + (c_calm - c_fast) * static_cast<double>(j) / static_cast<double>(E + 1);
    const long cap = j == E ? run.left() : std::min(share, run.left());
    const ParetoSample* best = nullptr;
    for (const ParetoSample& s : run.samples())
      if (s.feasible() && s.objectives[1] <= eps && (!best || s.objectives[0] < best->objectives[0])) best = &s;
    if (best) start = best->decision;
    start = run_nlopt(run, log, scaled_pipeline(p.settings, cap),
                      sub_run_cost(p, speed, std::max(eps, 1e-12), margin), solve_seed(seed, solve++), start);
  }
}

void run_weighted(const ParetoSettings& settings, std::uint64_t seed, ParetoRunLog& run, EvaluationCheckpoint* log) {
  const ParetoLawProblem& p = run.problem();
  const ObjectivePair r = p.reference;
  const long total = run.left();
  const std::size_t n = settings.weights.size();
  for (std::size_t i = 0; i < n && run.left() > 0 && !run.interrupted(); ++i) {
    const double w = settings.weights[i];
    const long budget = i + 1 == n ? run.left() : std::min(total / static_cast<long>(n), run.left());
    const TuneSettings s = scaled_pipeline(p.settings, budget);
    const auto scalar = [w, r](const ParetoSample& x) { return w * x.objectives[0] / r[0] + (1.0 - w) * x.objectives[1] / r[1]; };
    run_nlopt(run, log, s, sub_run_cost(p, scalar, std::nullopt), solve_seed(seed, i), {});
  }
}

}  // namespace

std::uint64_t pareto_run_seed(std::uint64_t seed, LawKind law, ParetoMethod method) {
  return stream_seed(seed, static_cast<std::uint64_t>(law) + 1, static_cast<std::uint64_t>(method) + 1);
}

void run_pareto_method(ParetoMethod method, const ParetoSettings& settings, std::uint64_t seed, ParetoRunLog& run,
                       EvaluationCheckpoint* log) {
  switch (method) {
    case ParetoMethod::nsga2:
    case ParetoMethod::moead: run_evolutionary(method, settings, seed, run); return;
    case ParetoMethod::epsilon: run_epsilon(settings, seed, run, log); return;
    case ParetoMethod::weighted: run_weighted(settings, seed, run, log); return;
  }
}

}  // namespace smctune
