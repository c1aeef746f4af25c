// Ensemble reducers on random data against straightforward sort-based computations:
// max >= CVaR >= mean, percentile by the type-7 definition, CVaR as the mean of the
// worst (1 - alpha) N values with a fractional boundary weight.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "objectives/ensemble_reducers.hpp"
#include "objectives/weighted_cost.hpp"

using namespace smctune;

namespace {

// Worst (1 - alpha) N values, taken from the top of a descending sort, the last one with
// the fraction that remains.
double tail_mean(std::vector<double> v, double alpha) {
  std::sort(v.begin(), v.end(), std::greater<>());
  const double mass = (1 - alpha) * static_cast<double>(v.size());
  double taken = 0.0, sum = 0.0;
  for (double x : v) {
    const double w = std::min(1.0, mass - taken);
    if (w <= 0.0) break;
    sum += w * x;
    taken += w;
  }
  return sum / mass;
}

}  // namespace

TEST_CASE("max >= CVaR >= mean, CVaR = tail mean, percentile = interpolated order statistic", "[reducers]") {
  std::mt19937_64 rng(12345);
  std::lognormal_distribution<double> dist(0.0, 1.0);
  std::vector<double> scratch;
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = 1 + rng() % 97;
    std::vector<double> v(n);
    for (double& x : v) x = dist(rng);
    std::vector<double> sorted = v;
    std::sort(sorted.begin(), sorted.end());
    const double mean = mean_of(v), max = max_of(v);
    CHECK(max == sorted.back());
    for (double alpha : {0.05, 0.5, 0.9, 0.95, 0.99}) {
      CAPTURE(n, alpha);
      const double cvar = cvar_of(v, alpha, scratch);
      CHECK(cvar <= max);
      CHECK(cvar >= mean * (1 - 1e-12));
      CHECK(cvar == Approx(tail_mean(v, alpha)).epsilon(1e-10));
    }
    for (double q : {1.0, 25.0, 50.0, 90.0, 100.0}) {
      const double h = static_cast<double>(n - 1) * q / 100.0;
      const std::size_t lo = static_cast<std::size_t>(h);
      const double expected = lo + 1 < n ? sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo])
                                         : sorted[lo];
      CHECK(percentile_of(v, q, scratch) == Approx(expected).epsilon(1e-14));
    }
  }
}

TEST_CASE("reducers on small known sets", "[reducers]") {
  std::vector<double> scratch;
  const std::vector<double> v = {4.0, 1.0, 3.0, 2.0};
  CHECK(mean_of(v) == 2.5);
  CHECK(percentile_of(v, 50.0, scratch) == 2.5);
  CHECK(percentile_of(v, 100.0, scratch) == 4.0);
  CHECK(cvar_of(v, 0.75, scratch) == Approx(4.0));        // worst quarter
  CHECK(cvar_of(v, 0.5, scratch) == Approx(3.5));         // worst half
  CHECK(cvar_of(v, 0.625, scratch) == Approx((4.0 + 0.5 * 3.0) / 1.5));
  CHECK(success_rate(1, 4) == 0.75);
  CHECK_THROWS_AS(mean_of(std::vector<double>{}), std::invalid_argument);
  CHECK_THROWS_AS(cvar_of(v, 1.0, scratch), std::invalid_argument);
  CHECK_THROWS_AS(percentile_of(v, 0.0, scratch), std::invalid_argument);
}

TEST_CASE("weighted cost: sum of weighted normalised aggregates plus the failure term", "[reducers][cost]") {
  WeightedCost cost;
  cost.terms = {CostTerm{0, 2.0, {}, 4.0, false}, CostTerm{1, 0.5, {AggregateKind::max, 0.0}, 1.0, false}};
  cost.failure_weight = 10.0;
  const std::vector<double> a = {8.0, 3.0}, s = {4.0, 1.0};
  CHECK(weighted_cost(cost, a, s, 0, 10) == Approx(2.0 * 8.0 / 4.0 + 0.5 * 3.0));
  CHECK(weighted_cost(cost, a, s, 5, 10) == Approx(2.0 * 8.0 / 4.0 + 0.5 * 3.0 + 10.0 * 0.5));
}
