#pragma once
// The tuned gains against the baseline (the study's own, i.e. the paper's) on each
// scenario set, on every objective of the catalogue and every requirement:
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
//
// Produces the "comparison" JSON of tuned.json, comparison.csv and the printed table.
// No I/O.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tune/tune_study.hpp"

namespace smctune {

struct ComparisonOutputs {
  nlohmann::json json;  // array, one object per set
  std::string csv;      // comparison.csv
  std::string table;    // human-readable
};

/// (baseline - tuned) / |baseline| for lower-is-better (the negative for higher); against
/// a zero baseline any worse tuned value reads -1, a better one +1, equal 0 (finite).
double directed_improvement(double baseline, double tuned, bool lower_is_better);

/// The comparison on the result's sets (tuning, then held-out when there is one).
ComparisonOutputs compare_with_baseline(const TuneStudyResult& result);

}  // namespace smctune
