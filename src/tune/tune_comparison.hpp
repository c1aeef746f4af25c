#pragma once
// The tuned gains against the baseline (the study's own, i.e. the paper's) on each
// scenario set, on every objective of the catalogue and every requirement, as values
// (report/tune_comparison_report.hpp writes the JSON, comparison.csv and the printed
// table from them):
//
// - objectives: the mean over the set of each objective (failure-penalised values),
//   with its direction (lower is better for every catalogue objective), unit, and for
//   the chattering figures the sample period Ts they were measured at; relative change
//   (baseline - tuned) / |baseline| signed so that > 0 means the tuned gains are better;
// - requirements: each limit resolved on that set (baseline limits against the baseline
//   gains' value on the same set), the value of both gains, the margin -g (a fraction of
//   the limit, >= 0 holds) and whether it holds;
// - dominance: the tuned gains dominate the baseline on a set when they are no worse on
//   every objective mean and every requirement aggregate, and better on at least one;
//   the objectives on which they are worse are listed.
#include <cstddef>
#include <string>
#include <vector>

#include "tune/tune_study.hpp"

namespace smctune {

/// (baseline - tuned) / |baseline| for lower-is-better (the negative for higher); against
/// a zero baseline any worse tuned value reads -1, a better one +1, equal 0 (finite).
double directed_improvement(double baseline, double tuned, bool lower_is_better);

struct ObjectiveChange {
  std::size_t objective = 0;        // catalogue index
  double baseline = 0.0, tuned = 0.0;  // means over the set
  double relative_improvement = 0.0;   // directed_improvement
};

struct RequirementChange {
  RequirementMargin baseline, tuned;   // the same limit, both gains
  double relative_improvement = 0.0;   // directed by the limit's sense
};

/// One set: its two evaluations (owned by the TuneStudyResult compared), the changes, and
/// the dominance verdict.
struct SetChange {
  std::string set, role;               // set name; tuning | heldout | heldout_ideal | heldout_same_estimator
  const Evaluation* baseline = nullptr;
  const Evaluation* tuned = nullptr;
  const RequirementCheck* tuned_check = nullptr;
  std::vector<ObjectiveChange> objectives;      // every catalogue objective, in order
  std::vector<RequirementChange> requirements;  // every resolved limit, in order
  std::vector<std::string> worse_on;   // objectives, then "requirement <label>"
  bool dominates = false;
};

/// The comparison on the result's sets (tuning, then held-out, then held-out in the ideal
/// loop, then held-out against the baseline gains behind the tuned velocity estimator,
/// when there are). The pointers refer into `result`, which must outlive it.
std::vector<SetChange> compare_with_baseline(const TuneStudyResult& result);

}  // namespace smctune
