#pragma once
// `smctune pareto STUDY` as a library call: the speed-versus-chattering fronts of each
// reaching law of [pareto].laws found by each method of [pareto].methods
// (tune/pareto_methods.hpp), with the same budget and the same requirements for all:
//
// 1. Requirement limits resolved once, against the paper's PDPRL gains (the study's
//    [controller] with law pdprl) on the tuning set (and, for the held-out margins, on
//    the held-out set): every law must meet the same numbers.
// 2. For each law, each method: a run of `budget` evaluations; every evaluated point is
//    kept (the run's archive). The run's front = the non-dominated feasible points of its
//    whole archive (not only a final population); its hypervolume (tune/pareto_front.hpp,
//    normalised by the reference box) after every `budget / 50` evaluations (the curve)
//    and at the end; its knee.
// 3. Each law's front: the non-dominated points over all its methods' fronts, its
//    hypervolume and knee; the paper's gains of that law on both sets (the marked
//    point); the share of each law's front dominated by each other law's front.
// 4. Every front point's gains evaluated on the held-out set (objectives, margins).
// 5. The verdict on the paper's claim that the PDPRL beats FPRL and DPRL once each is
//    tuned (docs/pareto.md): for each other law L, PDPRL "beats" L when its hypervolume
//    is higher AND L's front is dominated by PDPRL's in a larger share than PDPRL's by
//    L's. supported: PDPRL beats every other law; refuted: some other law beats PDPRL
//    by the same rule; mixed otherwise; "not assessed" without pdprl or another law.
//    Where each law leads: the segments of speed over which a law holds the points of
//    the all-law non-dominated front.
//
// Determinism: every evaluation goes through the project's evaluator one point at a
// time in the algorithm's order; same study + seed => same result at any thread count.
// Resume: hooks.checkpoint gives each run its evaluation log (replayed as a cache).
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "evaluate/evaluation_inputs.hpp"
#include "evaluate/requirements.hpp"
#include "tune/evaluation_checkpoint.hpp"
#include "tune/pareto_law_problem.hpp"
#include "tune/pareto_settings.hpp"
#include "tune/tune_settings.hpp"

namespace smctune {

struct ParetoProblem {
  std::string study;
  std::uint64_t seed = 1;
  ParetoSettings settings;
  TuneSettings tune;                        // search space and stages (the weighted method)
  ControllerSpec baseline;                  // the paper's gains ([controller])
  bool study_fixed_time = false;
  EvaluationInputs tuning;
  std::optional<EvaluationInputs> heldout;
  RequirementsSpec requirements;
};

/// A point's objectives and constraints on the held-out set.
struct HeldoutValues {
  ObjectivePair objectives{};
  std::vector<double> g;
  double violation = 0.0;
  bool feasible() const { return violation <= 0.0; }
};

struct ParetoFrontPoint {
  std::size_t sample = 0;              // index into the run's samples (its evaluation)
  ControllerSpec gains;
  std::optional<HeldoutValues> heldout;
  bool knee = false;                   // the run front's knee
  bool on_law_front = false;           // non-dominated over all methods of the law
};

struct HypervolumePoint {
  long evaluations = 0;
  double hypervolume = 0.0;
};

struct ParetoRun {
  LawKind law = LawKind::pdprl;
  ParetoMethod method = ParetoMethod::nsga2;
  std::uint64_t seed = 0;
  std::vector<std::string> parameters;  // the law's searched coordinates
  std::vector<ParetoSample> samples;    // the archive, in evaluation order
  long feasible = 0;                    // feasible evaluations
  std::vector<ParetoFrontPoint> front;  // ascending speed
  double hypervolume = 0.0;
  std::vector<HypervolumePoint> curve;
};

struct PaperPoint {
  ControllerSpec gains;
  ObjectivePair objectives{};
  std::vector<double> g;
  double violation = 0.0;
  std::optional<HeldoutValues> heldout;
};

struct LawFront {
  LawKind law = LawKind::pdprl;
  struct Member {
    std::size_t run = 0;    // index into ParetoResult::runs
    std::size_t point = 0;  // index into that run's front
  };
  std::vector<Member> points;  // ascending speed
  double hypervolume = 0.0;
  std::size_t knee = 0;        // index into points (when not empty)
  PaperPoint paper;
};

struct FrontSegment {
  LawKind law = LawKind::pdprl;
  double speed_from = 0.0, speed_to = 0.0;  // objective units
  std::size_t points = 0;
};

/// One other law's tuned front against the PDPRL's (the verdict's evidence).
struct LawComparison {
  LawKind law = LawKind::fprl;
  double pdprl_hypervolume = 0.0;  // normalised, of the PDPRL's front
  double hypervolume = 0.0;        // normalised, of this law's front
  double dominated_by_pdprl = 0.0; // share of this law's front dominated by the PDPRL's
  double dominating_pdprl = 0.0;   // share of the PDPRL's front dominated by this law's
};

enum class VerdictOutcome { supported, refuted, mixed, not_assessed };
std::string_view to_string(VerdictOutcome outcome);  // "supported" | "refuted" | "mixed" | "not assessed"

/// The claim "the PDPRL beats FPRL and DPRL once each is tuned" judged on the fronts:
/// supported when the PDPRL beats every other law on both hypervolume and dominance,
/// refuted when another law beats it on both, mixed otherwise; not assessed without the
/// PDPRL and another law. The sentence is report/'s (pareto_verdict_text).
struct ParetoVerdict {
  VerdictOutcome outcome = VerdictOutcome::not_assessed;
  std::vector<LawComparison> against;  // every other law, in result order
  std::vector<FrontSegment> segments;  // lowest chattering for a given speed (all-law front)
};

struct ParetoResult {
  std::string study;
  std::uint64_t seed = 1;
  ParetoSettings settings;
  std::vector<std::string> limit_labels;       // requirement limits, in g order
  std::vector<ResolvedLimit> limits;           // resolved on the tuning set
  std::vector<ResolvedLimit> heldout_limits;   // resolved on the held-out set
  bool has_heldout = false;
  std::vector<ParetoRun> runs;                 // law-major, in [pareto] order
  std::vector<LawFront> laws;
  std::vector<std::vector<double>> dominated_share;  // [i][j]: of law i's front, by law j's
  std::vector<FrontSegment> segments;
  ParetoVerdict verdict;
  bool interrupted = false;
  EvaluatorBackend backend = EvaluatorBackend::batch;  // as the tuning set's evaluator ran it
  int batch_width = 0;                                 // its lanes (0: the scalar backend)
};

struct ParetoHooks {
  /// The run's checkpoint (may return null), opened before the run.
  std::function<EvaluationCheckpoint*(LawKind law, ParetoMethod method, std::size_t dimension,
                                      const std::vector<std::string>& logged_names)>
      checkpoint;
  /// After each run (progress).
  std::function<void(const ParetoRun& run)> run_done;
};

/// Runs the study (see the header). Throws StudyError for bad input before any run.
ParetoResult pareto_study(const ParetoProblem& problem, const std::atomic<bool>* interrupt, const ParetoHooks& hooks);

/// The verdict of fronts with these hypervolumes and shares (laws in result order).
ParetoVerdict pareto_verdict(const std::vector<LawKind>& laws, const std::vector<double>& hypervolumes,
                             const std::vector<std::vector<double>>& dominated_share,
                             const std::vector<FrontSegment>& segments);

}  // namespace smctune
