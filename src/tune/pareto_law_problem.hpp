#pragma once
// One law's bi-objective search of `smctune pareto` (tune/pareto_study.hpp): the
// parameter space of [tune] for that law (its reaching-law gains only, eps2 eliminated
// for the PDPRL, surfaces shared), the tuning-set evaluator, and the study's requirement
// limits resolved ONCE for all laws (against the paper's PDPRL gains, as the PDPRL space represents them, on the tuning set,
// so every law meets the same numbers).
//
//   objectives   f = (mean speed, mean chattering) over the tuning set, objective units
//   constraints  g_i <= 0 (src/evaluate/requirements.hpp), violation v = sum max(0, g_i)
//
// ParetoRunLog evaluates one (law, method) run's points in order and is its archive: the
// k-th call of a resumed run must ask for the k-th logged point bit for bit and then
// takes the logged values (as `tune --resume`, tune/evaluation_checkpoint.hpp). Records:
// stage 0, cost = the feasibility-first scalar of f_1 / r_1 (unused on replay), objectives
// = (f_1, f_2, g_1, ..., g_m). The budget and a SIGINT stop the run by RunStopped.
// prefetch() evaluates a generation's points together (tune/generation_replay.hpp); their
// evaluate() calls, in order, then take those results.
#include <atomic>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "evaluate/evaluator.hpp"
#include "evaluate/requirements.hpp"
#include "tune/evaluation_checkpoint.hpp"
#include "tune/generation_replay.hpp"
#include "tune/pareto_front.hpp"
#include "tune/parameter_space.hpp"
#include "tune/tune_settings.hpp"

namespace smctune {

/// One evaluated point.
struct ParetoSample {
  long index = 0;                  // within its run
  std::vector<double> decision;    // unit box of the law's space
  ObjectivePair objectives{};      // (speed, chattering), means over the tuning set
  std::vector<double> g;           // requirement constraints, limit order
  double violation = 0.0;          // sum max(0, g_i)
  bool feasible() const { return violation <= 0.0; }
};

struct ParetoLawProblem {
  LawKind law = LawKind::pdprl;
  TuneSettings settings;                        // [tune] for this law: free parameters it uses
  ParameterSpace space;
  std::shared_ptr<const Evaluator> tuning;
  std::vector<ResolvedLimit> limits;            // common to every law
  std::size_t speed = 0, chattering = 0;        // catalogue indices
  ObjectivePair reference{1.0, 1.0};            // hypervolume reference, objective units
  /// Replaces the evaluator when set (tests: functions with a known front, e.g. ZDT1).
  /// Called from several TBB threads at once (a generation's points): thread-safe.
  std::function<ParetoSample(const ControllerSpec&)> evaluate;
};

/// Whether `law` reads parameter `name` (FPRL: k, k2, r1; DPRL: k1, k2, r, r1; PDPRL:
/// k, k1, k2, eps1, eps2, eps1_share, alpha*, beta*; every law: surfaces and observer).
bool law_uses_parameter(LawKind law, const std::string& name);

/// [tune] restricted to what `law` uses (free and fixed parameters), with law set.
TuneSettings settings_for_law(const TuneSettings& tune, LawKind law);

/// f and g of an evaluation (the sample's decision and index left empty).
ParetoSample sample_of(const ParetoLawProblem& problem, const Evaluation& evaluation);

/// f and g of a controller: problem.evaluate, else the tuning set's evaluation.
ParetoSample evaluate_point(const ParetoLawProblem& problem, const ControllerSpec& controller);

/// Thrown out of an evaluation when the run's budget is spent or a SIGINT arrived.
struct RunStopped : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ParetoRunLog {
 public:
  ParetoRunLog(const ParetoLawProblem& problem, EvaluationCheckpoint* log, long budget,
               const std::atomic<bool>* interrupt);

  /// Evaluates (or replays) y; throws RunStopped when the budget is spent or on SIGINT.
  const ParetoSample& evaluate(std::span<const double> y);

  /// Evaluates `points` ahead of their evaluate() calls, as one pool of work
  /// (Evaluator::evaluate_many: threads and ranks). What an evaluation throws is thrown
  /// by its evaluate() call.
  void prefetch(const std::vector<std::vector<double>>& points);

  /// The next evaluate() replays the --resume log.
  bool replaying() const { return log_ && samples_.size() < log_->replay().size(); }

  /// Adds samples evaluated elsewhere (an NLopt stage's history) to the archive.
  void adopt(ParetoSample sample);

  const std::vector<ParetoSample>& samples() const { return samples_; }
  long left() const { return budget_ - static_cast<long>(samples_.size()); }
  bool interrupted() const { return interrupt_ && interrupt_->load(); }
  const std::atomic<bool>* interrupt_flag() const { return interrupt_; }
  const ParetoLawProblem& problem() const { return problem_; }

 private:
  const ParetoLawProblem& problem_;
  EvaluationCheckpoint* log_;
  long budget_;
  const std::atomic<bool>* interrupt_;
  std::vector<ParetoSample> samples_;
  struct Prefetched {
    ParetoSample sample;
    std::exception_ptr error;
  };
  std::map<GenerationReplay::Key, Prefetched> prefetched_;
};

/// The names a run logs per evaluation: mean_<speed>, mean_<chattering>, then one per limit.
std::vector<std::string> pareto_logged_names(const std::string& speed, const std::string& chattering,
                                             const std::vector<std::string>& constraint_names);

}  // namespace smctune
