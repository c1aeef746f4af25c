#pragma once
// The evaluator: one controller over a study's scenario set, in parallel, with the
// study's objectives aggregated and combined into one scalar cost. Built
// once per study from typed EvaluationInputs (scenarios resolved, disturbances built,
// baseline scales computed); evaluate() can then be called many times, from
// any thread, for any gains (it is const and keeps no state between calls).
//
// Parallel by slots: tbb::parallel_for over the set's units (a batch of the batch
// backend, or one scenario) writes scenario i's result into slot i; with several MPI
// ranks the ranks claim the units as they go and rank 0 places each in its slots;
// aggregates and the cost are reduced afterwards in index order. Random streams
// come from (seed, scenario id), fixed at construction, never from the thread. Same
// inputs => byte-identical Evaluation at any thread count (tbb::global_control or the
// calling task_arena decides the count). Per scenario: no allocation, no I/O.
//
// "baseline" scales ([objective] terms) are the study's own gains evaluated here, once,
// at construction, for each of the study's laws (and [objective].baseline_law).
//
// Failures (non_finite, fell, singular_control) are penalised per objective and floored
// at the set's worst completed value (objectives/failure_penalty.hpp), counted, and
// charged in the cost
// (objectives/weighted_cost.hpp). The cost is always finite.
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "evaluate/evaluation_inputs.hpp"
#include "objectives/ensemble_reducers.hpp"
#include "objectives/objective_catalog.hpp"
#include "objectives/weighted_cost.hpp"
#include "scenario/scenario_set.hpp"
#include "sim/simulation.hpp"

namespace smctune {

class RankSession;

/// One scenario's run: status and the (failure-penalised when failed) objectives.
struct ScenarioOutcome {
  SimulationStatus status = SimulationStatus::completed;
  double t_end = 0.0;         // s
  bool failed = false;        // status != completed
  ObjectiveValues values{};   // catalogue order, always finite
};

/// An objective reduced over the set (of the penalised values).
struct ObjectiveAggregates {
  double mean = 0.0;
  double max = 0.0;
  double p90 = 0.0;     // percentile 90
  double cvar90 = 0.0;  // CVaR(0.9)
};

struct Evaluation {
  LawKind law = LawKind::pdprl;
  double cost = 0.0;                                  // J, finite
  std::size_t failures = 0;
  double success_rate = 1.0;
  double Ts_min = 0.0;  // s, least sample period over the set (chattering figures depend on Ts)
  double Ts_max = 0.0;  // s, largest (= Ts_min when the set shares one Ts)
  std::array<ObjectiveAggregates, objective_count> aggregated{};  // every objective
  std::vector<double> term_values;                    // A_j of each cost term (objective units)
  std::vector<double> term_scales;                    // s_j used
  std::vector<ScenarioOutcome> scenarios;             // slot i = scenario id i
};

class Evaluator {
 public:
  /// Resolves inputs.scenario_set (empty: the default) and computes the baseline scales.
  /// Throws StudyError for bad input (nothing has run or been written then).
  explicit Evaluator(const EvaluationInputs& inputs);
  ~Evaluator();
  Evaluator(Evaluator&&) noexcept;
  Evaluator& operator=(Evaluator&&) noexcept;

  /// The controller (its gains, surfaces, modes, observer) with reaching law `law` over
  /// every scenario. Plant parameters, x0, Ts and disturbance come from the scenarios;
  /// horizon, substeps, fall limit and metric settings from the study. Thread-safe.
  Evaluation evaluate(const ControllerSpec& controller, LawKind law) const;

  /// evaluate(controllers[j], law) for every j, the same bits, as one pool of work: the
  /// candidates' units (batches, or scenarios), where a batch would leave lanes free
  /// several candidates side by side in one batch's lanes (generation_run_count); in one
  /// process one TBB task per unit, with several MPI ranks one exchange for all of them,
  /// whose units every thread of every rank claims as it goes
  /// (evaluate/rank_distribution.hpp: dynamic, guided chunks). Thread-safe; throws what
  /// evaluate() throws.
  std::vector<Evaluation> evaluate_many(const std::vector<ControllerSpec>& controllers, LawKind law) const;

  /// How many runs (batches of the batch backend, or single scenarios) evaluate_many of
  /// these controllers takes on the cores it has now (threads, times the ranks): the
  /// candidates' units, fewer where a generation runs its candidates side by side in the
  /// lanes of a batch whose scenarios leave lanes free, in at least as many runs as cores
  /// where it has that many candidates (docs/batch-backend.md "Lanes across candidates").
  /// Simulates nothing.
  std::size_t generation_run_count(const std::vector<ControllerSpec>& controllers, LawKind law) const;

  /// evaluate(study's controller, law): the baseline (the paper's gains).
  Evaluation evaluate_baseline(LawKind law) const;

  const ScenarioSet& scenario_set() const;
  const WeightedCost& cost() const;
  const ControllerSpec& baseline_controller() const;
  const SimulationOptions& simulation_options() const;  // shared by every scenario (Ts per scenario)
  /// The backend in use (batch only when a width is available) and its lanes per batch
  /// (0 for scalar).
  EvaluatorBackend backend() const;
  int batch_width() const;

  /// Several MPI ranks (evaluate/rank_distribution.hpp): an Evaluator built on rank 0
  /// gives each worker a copy of its scenarios and its batch width (width 0 asked: the
  /// widest every rank runs; an explicit width a worker's CPU cannot run fails the set-up
  /// with a message naming --batch-width), and every evaluation (the baseline runs at construction included) is
  /// a generation of one: its units claimed by the ranks while it runs, the replies
  /// placed in scenario order before any reduction, so the Evaluation is the same bits as
  /// one process's. A worker rank calls serve_ranks() instead of running the program:
  /// it serves rank 0's evaluators until rank 0 stops it, and returns 0.
  static int serve_ranks(RankSession& session);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace smctune
