#pragma once
// `smctune tune STUDY` as a library call: tunes the [tune] law over the
// tuning set with the study's weighted cost (src/evaluate/), then evaluates the tuned
// and the baseline gains (the study's [controller], i.e. the paper's) on the tuning set
// and on the held-out set. Typed in, typed out: study/ builds the TuneProblem
// (tune_problem(study)), report/ writes the TuneStudyResult (tuned.json, history.csv,
// comparison.csv: report/tune_report.hpp), cli/ opens the checkpoint and adds the
// provenance.
//
// Requirements ([requirements], docs/requirements.md): limits resolved on each set against
// the baseline there; on the tuning set they are the tuner's constraints. The baseline is
// the study's gains as the search space represents them (its start point, so it meets
// every "baseline" limit exactly).
//
// Order of work: every input is validated (StudyError) when the problem is built, before
// the checkpoint is opened, so a refused run writes nothing. An interrupt still returns
// a result, from the best point so far, with termination "interrupted".
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "evaluate/evaluator.hpp"
#include "evaluate/requirements.hpp"
#include "tune/evaluation_checkpoint.hpp"
#include "tune/parameter_space.hpp"
#include "tune/progress_reporter.hpp"
#include "tune/reach_time_constraint.hpp"
#include "tune/robustness_curves.hpp"
#include "tune/tune_settings.hpp"
#include "tune/tuner.hpp"
#include "tune/tuning_cost.hpp"

namespace smctune {

/// One tuning run's inputs. The evaluators are built once here (scenarios resolved,
/// baseline scales computed), so a bad set refuses before anything is written.
struct TuneProblem {
  std::string study;                            // the study's name
  std::uint64_t seed = 1;                       // the optimisers' (Study::search_seed); the scenarios have their own
  TuneSettings settings;
  ParameterSpace space;                         // settings around the study's controller
  std::shared_ptr<const Evaluator> tuning;      // the [tune].scenario_set
  std::shared_ptr<const Evaluator> heldout;     // the [tune].heldout_set; null: none
  std::shared_ptr<const Evaluator> heldout_ideal;  // the held-out set in the ideal loop (a study on a
                                                   // rig: what the ideal model says); null: none
  std::optional<EvaluationInputs> robustness;   // a study on a rig: the held-out set whose rig the
                                                // robustness curves vary (tune/robustness_curves.hpp)
  std::optional<ReachTimeConstraint> reach_limit;
  RequirementsSpec requirements;                // [requirements]: constraints on the tuning set

  /// Builds space, evaluators and the reach-time constraint. Throws StudyError.
  static TuneProblem build(std::string study, std::uint64_t seed, const TuneSettings& settings,
                           const ControllerSpec& baseline, bool study_fixed_time, const EvaluationInputs& tuning,
                           const std::optional<EvaluationInputs>& heldout,
                           const RequirementsSpec& requirements = {});
};

struct TuneStudyOptions {
  EvaluationCheckpoint* checkpoint = nullptr;   // null: no checkpoint (nothing resumable)
  const std::atomic<bool>* interrupt = nullptr;
  ProgressMode progress = ProgressMode::none;
};

/// The tuned or the baseline gains on one scenario set.
struct SetComparison {
  std::shared_ptr<const Evaluator> evaluator;   // the set (name, cost terms)
  std::string role;                             // "tuning" | "heldout" | "heldout_ideal" | "heldout_same_estimator"
  Evaluation tuned;
  Evaluation baseline;
  RequirementCheck tuned_check;                 // [requirements], limits resolved on this set
  RequirementCheck baseline_check;
};

/// The result's standing against the study's [requirements] on the tuning set:
/// unconstrained (no requirements), feasible (every requirement holds at the tuned
/// gains), infeasible (no evaluated point met them all: the gains are the least-violating
/// point; `smctune tune` then exits with code 3, docs/requirements.md).
enum class TuneStatus { unconstrained, feasible, infeasible };

std::string_view to_string(TuneStatus status);

struct TuneStudyResult {
  std::string study;
  std::uint64_t seed = 1;
  TuneSettings settings;
  ParameterSpace space;
  std::vector<std::string> objective_names;     // logged with every evaluation
  TuneSummary summary;
  TuneStatus status = TuneStatus::unconstrained;    // against [requirements] on the tuning set
  std::vector<std::string> constraint_names;    // logged after the objectives, one per limit
  ControllerSpec tuned;                         // space.controller(summary.best_decision)
  SetComparison tuning;
  std::optional<SetComparison> heldout;
  std::optional<SetComparison> heldout_ideal;   // role "heldout_ideal": the held-out set without the rig
  std::optional<SetComparison> heldout_same_estimator;  // role "heldout_same_estimator": the held-out set
                                                // on the rig, the baseline gains behind the tuned velocity
                                                // estimator; only when the search changed a setting the
                                                // estimator reads: what the gains add to the estimator
  std::optional<ControllerSpec> same_estimator_baseline;  // that comparison's baseline controller
  std::vector<std::string> moved_estimator_keys;  // the settings it changed (changed_velocity_estimator_keys)
  std::optional<RobustnessCurves> robustness;   // on a rig: tuned and baseline against encoder, noise, delay
  std::optional<ReachTimeCheck> reach_time;           // tuned gains
  std::optional<ReachTimeCheck> baseline_reach_time;  // baseline gains
};

/// The objectives logged with every evaluation: failures, then each objective's mean.
std::vector<std::string> logged_objective_names();

/// What the checkpoint logs per evaluation: logged_objective_names(), then one value per
/// requirement constraint of the problem (g_i).
std::vector<std::string> logged_names(const TuneProblem& problem);

/// One metric of the comparison of the baseline and the tuned gains on a set.
struct ComparedMetric {
  std::string name;
  double baseline;
  double tuned;
};

/// cost, the means of settling_time_x1, settling_time_x3, chattering_tv,
/// chattering_energy, overshoot_x1, max_abs_u, and failures.
std::vector<ComparedMetric> compared_metrics(const Evaluation& baseline, const Evaluation& tuned);

/// (baseline - tuned) / |baseline|; against a zero baseline (e.g. no failures) any
/// positive tuned value reads as -1 (-100 %), never -inf, so no output holds a non-finite.
double relative_improvement(double baseline, double tuned);

TuneStudyResult tune_study(const TuneProblem& problem, const TuneStudyOptions& options);

/// The requirement limits of `problem` resolved against its baseline (the study's gains)
/// on the tuning set, as tune_study resolves them.
std::vector<ResolvedLimit> tuning_limits(const TuneProblem& problem);

/// What tune_study minimises: the weighted cost over the tuning set (plus the reach-time
/// penalty when [tune] sets reach_time_max), the requirements' g_i as constraints.
/// `problem` and `limits` must outlive the returned cost.
TuningCost tuning_cost(const TuneProblem& problem, const std::vector<ResolvedLimit>& limits);

}  // namespace smctune
