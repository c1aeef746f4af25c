#pragma once
// The NLopt driver of `smctune tune`: runs the [[tune.stage]] pipeline (e.g. a
// global search then a local polish) over a ParameterSpace, minimising a TuningCost.
// pagmo2 stages (cmaes, xnes, sade, pso; tune/nlopt_algorithm.hpp) run through the same
// evaluate path (caps, log, replay, feasibility-first ranking; no NLopt constraints).
//
// - Each stage starts from the best point so far (the first from the baseline gains,
//   clamped into the box, or from TuneRunOptions::start when given: a warm start) and stops on its evaluation cap, its time budget, the run's
//   time budget, its tolerances (ftol_rel, xtol_rel), or an interrupt.
// - nlopt::srand(stage seed) in this (the optimising) thread before each stage; the
//   stage seed mixes the run seed and the stage index (splitmix64).
// - NaN or inf never reaches NLopt: a non-finite cost becomes settings.nonfinite_cost.
// - No exception crosses the NLopt callback: it is caught, the run is stopped with
//   force_stop(), and rethrown as TuneEvaluationError (naming the evaluation, stage and
//   point) once optimize() has returned.
// - Every evaluation is appended to the checkpoint (EvaluationCheckpoint) before NLopt sees its cost; with
//   resume, the log's records are replayed as a cache (same seed => same path, same bits).
// - `interrupt` (set by a SIGINT handler) stops the run after the evaluation in
//   progress; the summary then says "interrupted" and holds the best point so far.
// - Requirements (TuningCost::constraint_names, g_i <= 0): a stage whose algorithm takes
//   inequality constraints (stage_takes_inequalities: GN_ISRES, LN_COBYLA, AUGLAG, and
//   AUGLAG_EQ with LN_COBYLA as its local) gets each g_i as an NLopt inequality
//   constraint (tolerance 0) and the cost J as its objective; every other stage
//   minimises the feasibility-first scalar of src/tune/feasibility_ranking.hpp. The
//   constraint callbacks reuse the evaluation at the same point (bit for bit), so one
//   point costs one simulation of the set whatever NLopt's call order.
//   Logged records hold the objectives followed by the constraint values.
// The best point is the first evaluation that ranks first feasibility-first (feasible
// before infeasible, then least cost; infeasible by least total violation; ties:
// earliest). Without requirements that is the least cost.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "tune/evaluation_checkpoint.hpp"
#include "tune/parameter_space.hpp"
#include "tune/progress_reporter.hpp"
#include "tune/tune_settings.hpp"
#include "tune/tuning_cost.hpp"

namespace smctune {

struct TuneRunOptions {
  std::uint64_t seed = 1;
  EvaluationCheckpoint* log = nullptr;          // null: no checkpoint
  const std::atomic<bool>* interrupt = nullptr;  // null: not interruptible
  ProgressReporter* progress = nullptr;          // null: silent
  std::vector<double> start;                     // first stage's start (unit box); empty: the baseline
};

/// Why a stage (or the run) stopped.
enum class TuneTermination {
  converged,          // NLopt SUCCESS
  stop_value,         // STOPVAL_REACHED
  ftol_reached,       // tolerance (ftol_rel)
  xtol_reached,       // tolerance (xtol_rel)
  evaluation_budget,  // max_evaluations (NLopt's or our own cap)
  time_budget,        // max_time of the stage or the run
  forced_stop,        // NLopt FORCED_STOP without a reason of ours
  roundoff_limited,   // ROUNDOFF_LIMITED
  interrupted,        // SIGINT
  failed,             // an evaluation threw (TuneEvaluationError follows)
  nlopt_failure,      // NLopt threw a runtime error (detail: its message)
  other_result,       // any other NLopt result code (detail: its name)
  not_run,            // an earlier stage stopped the run
};

/// A termination and, for nlopt_failure and other_result, its detail.
struct Termination {
  TuneTermination reason = TuneTermination::not_run;
  std::string detail;

  /// As outputs print it: "converged", "stop value", "tolerance (ftol_rel)",
  /// "tolerance (xtol_rel)", "evaluation budget", "time budget", "forced stop",
  /// "roundoff limited", "interrupted", "failed", "nlopt failure: <detail>", <detail>,
  /// "not run".
  std::string text() const;
};

struct StageSummary {
  std::string algorithm;
  std::string local;             // subsidiary optimiser, if any
  std::uint64_t nlopt_seed = 0;  // passed to nlopt::srand
  long evaluations = 0;
  long first_evaluation = 0;     // index of its first evaluation in the history
  double best_cost = 0.0;        // best over the run when the stage ended
  std::string constraint_handling;  // "none" | "nlopt inequality constraints" | "feasibility-first ranking"
  std::string nlopt_result;      // NLopt's return code (or the exception it threw)
  Termination termination;
};

struct TuneSummary {
  std::vector<EvaluationRecord> history;  // every evaluation, in order
  long best_index = -1;
  std::vector<double> start_decision;
  std::vector<double> best_decision;
  double best_cost = 0.0;
  bool best_feasible = true;      // every requirement holds at the best point (tuning set)
  double best_violation = 0.0;    // its total scaled violation, sum max(0, g_i)
  std::vector<StageSummary> stages;
  Termination termination;  // the run's: interrupted, time budget, or the last stage's
  bool interrupted = false;
  long replayed = 0;        // evaluations taken from the log (provenance)
  double wall_time = 0.0;   // s (provenance)
};

/// An evaluation threw: the run was stopped through force_stop. what() names the
/// evaluation index, stage, algorithm and point, then the original message.
class TuneEvaluationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

TuneSummary run_tuner(const ParameterSpace& space, const TuningCost& cost, const TuneSettings& settings,
                      const TuneRunOptions& options);

/// Whether the stage hands requirements to NLopt as inequality constraints.
bool stage_takes_inequalities(const TuneStage& stage);

/// sum_i max(0, g_i) of a record's constraint values (the trailing `constraint_count`
/// entries of its objectives).
double record_violation(const EvaluationRecord& record, std::size_t constraint_count);

/// The NLopt seed of stage `stage` of a run seeded `seed`.
std::uint64_t stage_seed(std::uint64_t seed, std::size_t stage);

}  // namespace smctune
