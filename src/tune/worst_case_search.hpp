#pragma once
// Search for the worst case instead of sampling it (`smctune validate`): maximise a
// violation g(u) over the unit box u in [0, 1]^n (the caller maps u to its uncertainty
// box), starting from the best of a Monte Carlo sample, in two NLopt stages:
//
//   1. GN_DIRECT_L (deterministic global: Gablonsky-Kelley locally biased DIRECT) with
//      half the budget, then
//   2. LN_BOBYQA (local, derivative-free) from the best point so far (DIRECT's or the
//      sample's), initial step 0.1, with the rest.
//
// g should be finite (the caller's penalty for failed runs makes it so); a non-finite
// value counts as -inf (never the worst), so a NaN cannot win. Every evaluation is counted; `found_at` is the evaluation (1-based,
// the sample's first) that found the maximum. Exceptions from g stop NLopt
// (force_stop) and are rethrown after it returns. Deterministic: no random numbers.
#include <cstddef>
#include <functional>
#include <span>
#include <vector>

namespace smctune {

struct WorstCaseSearchResult {
  std::vector<double> worst;   // u of the largest g found
  double value = 0.0;          // g there
  std::size_t found_at = 0;    // the evaluation that found it (1-based; <= sample size: the sample's)
  std::size_t evaluations = 0; // search evaluations, after the sample
};

/// g over [0, 1]^n from `sample` (points, their g values: the Monte Carlo sample, which
/// counts as the first sample.size() evaluations), with at most `budget` more.
WorstCaseSearchResult maximise_over_unit_box(const std::function<double(std::span<const double>)>& g,
                                             std::size_t dimension, std::span<const std::vector<double>> sample,
                                             std::span<const double> sample_values, std::size_t budget);

}  // namespace smctune
