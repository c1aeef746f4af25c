#pragma once
// The evaluator: one controller over a study's scenario set, in parallel, with the
// study's objectives aggregated and combined into one scalar cost (DESIGN.md "Data
// flow"). Built once per study (scenarios resolved, disturbances built, [objective]
// parsed, baseline scales computed); evaluate() can then be called many times, from
// any thread, for any gains (it is const and keeps no state between calls).
//
// Parallel by slots (STYLE 9): tbb::parallel_for over scenarios writes result i into
// slot i; aggregates and the cost are reduced afterwards in index order. Random streams
// come from (seed, scenario id), fixed at construction, never from the thread. Same
// inputs => byte-identical Evaluation at any thread count (tbb::global_control or the
// calling task_arena decides the count). Per scenario: no allocation, no I/O.
//
// "baseline" scales ([objective] terms) are the study's own gains evaluated here, once,
// at construction, for each of the study's laws (and [objective].baseline_law).
//
// Failures (non_finite, fell, singular_control) are penalised per objective
// (objectives/failure_penalty.hpp), counted, and charged in the cost
// (objectives/weighted_cost.hpp). The cost is always finite.
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "objectives/ensemble_reducers.hpp"
#include "objectives/objective_catalog.hpp"
#include "objectives/weighted_cost.hpp"
#include "scenario/scenario_set.hpp"
#include "sim/simulation.hpp"

namespace smctune {

struct Study;

/// Which simulator runs the scenarios (docs/batch-backend.md). `batch` advances W
/// scenarios that share Ts in lock-step on SIMD lanes, the same maths as `scalar` with
/// vector sin, cos and pow: metrics agree with the scalar path's to the documented
/// tolerance, statuses exactly. Where no batch width is available (no SIMD support
/// compiled in or run by the CPU) `batch` falls back to `scalar`.
enum class EvaluatorBackend { scalar, batch };

std::string_view to_string(EvaluatorBackend backend);

struct BackendOptions {
  EvaluatorBackend backend = EvaluatorBackend::batch;
  int batch_width = 0;  // lanes per batch: 0 = the widest this CPU runs (8 AVX-512, 4 AVX2, 2 SSE2)
};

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
  std::array<ObjectiveAggregates, objective_count> aggregated{};  // every objective
  std::vector<double> term_values;                    // A_j of each cost term (objective units)
  std::vector<double> term_scales;                    // s_j used
  std::vector<ScenarioOutcome> scenarios;             // slot i = scenario id i
};

class Evaluator {
 public:
  /// Resolves the scenario set (empty: the study's default) and the [objective] table.
  /// Throws StudyError for bad input (nothing has run or been written then).
  /// `backend` chooses the simulator for every evaluation, the baseline's included.
  explicit Evaluator(const Study& study, std::string_view scenario_set = {}, BackendOptions backend = {});
  ~Evaluator();
  Evaluator(Evaluator&&) noexcept;
  Evaluator& operator=(Evaluator&&) noexcept;

  /// The controller (its gains, surfaces, modes, observer) with reaching law `law` over
  /// every scenario. Plant parameters, x0, Ts and disturbance come from the scenarios;
  /// horizon, substeps, fall limit and metric settings from the study. Thread-safe.
  Evaluation evaluate(const ControllerSpec& controller, LawKind law) const;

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

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace smctune
