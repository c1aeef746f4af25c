#pragma once
// A study's scalar cost: the [objective] table's terms combined into one number,
//
//   J = sum_j w_j A_j / s_j + w_fail (failures / N)
//
// A_j the term's aggregate (mean, max, percentile, CVaR) over the N scenarios of its
// objective's (failure-penalised) values, s_j > 0 its normalisation scale: a number in
// the objective's units, or "baseline": the same aggregate for the study's own gains
// and the same law, or a study-chosen reference law (then the baseline of that law
// scores sum_j w_j plus its failure term); a baseline
// aggregate below 1e-12 falls back to s_j = 1. w_fail (default 10) charges failures on
// top of their penalised objective values. J is finite by construction (values are
// capped, objectives/failure_penalty.hpp); a non-finite J would be replaced by the cap.
#include <cstddef>
#include <span>
#include <vector>

#include "objectives/ensemble_reducers.hpp"

namespace smctune {

struct CostTerm {
  std::size_t objective = 0;  // index in objective_catalog()
  double weight = 1.0;        // w_j >= 0
  Aggregate aggregate;        // how A_j reduces the scenarios
  double scale = 1.0;         // s_j > 0 (replaced by the baseline when scale_is_baseline)
  bool scale_is_baseline = false;
};

struct WeightedCost {
  std::vector<CostTerm> terms;
  double failure_weight = 10.0;  // w_fail >= 0
};

inline constexpr double baseline_scale_floor = 1e-12;

/// J from the terms' aggregates A_j (same order as cost.terms) and resolved scales s_j.
double weighted_cost(const WeightedCost& cost, std::span<const double> term_aggregates,
                     std::span<const double> scales, std::size_t failures, std::size_t count);

}  // namespace smctune
