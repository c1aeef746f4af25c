// The 95 % interval of a mean over repeats (src/tune/mean_interval.hpp): against
// Student's t from tables, its coverage on normal samples, and the ordering rule that
// calls one method better than another only where the intervals separate.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "tune/mean_interval.hpp"

using namespace smctune;

TEST_CASE("mean interval: Student's t interval of 1..5 as computed by hand from the t table", "[tune][repeats]") {
  // mean 3, s = sqrt(2.5), t_{0.975,4} = 2.7764451051977987 (tables), half = t s / sqrt(5).
  const MeanInterval m = mean_interval({1.0, 2.0, 3.0, 4.0, 5.0});
  const double half = 2.7764451051977987 * std::sqrt(2.5) / std::sqrt(5.0);
  CHECK(m.repeats == 5);
  CHECK(m.mean == Approx(3.0).epsilon(1e-15));
  CHECK(m.standard_deviation == Approx(std::sqrt(2.5)).epsilon(1e-14));
  CHECK(m.lower == Approx(3.0 - half).epsilon(1e-12));
  CHECK(m.upper == Approx(3.0 + half).epsilon(1e-12));
  CHECK(m.spread_known);
  // Two repeats: one degree of freedom is the Cauchy law, t_p = tan(pi (p - 1/2)) in
  // closed form; values 1, 2: s = 1/sqrt(2).
  const MeanInterval two = mean_interval({1.0, 2.0});
  const double t1 = std::tan(std::numbers::pi * 0.475);
  CHECK(two.upper - two.mean == Approx(t1 * (1.0 / std::sqrt(2.0)) / std::sqrt(2.0)).epsilon(1e-12));
}

TEST_CASE("mean interval: one repeat has no spread, bad input throws", "[tune][repeats]") {
  const MeanInterval one = mean_interval({0.25});
  CHECK(one.mean == 0.25);
  CHECK(one.lower == 0.25);
  CHECK(one.upper == 0.25);
  CHECK_FALSE(one.spread_known);
  CHECK_THROWS_AS(mean_interval({}), std::invalid_argument);
  CHECK_THROWS_AS(mean_interval({1.0, NAN}), std::invalid_argument);
  CHECK_THROWS_AS(mean_interval({1.0, 2.0}, 1.0), std::invalid_argument);
}

TEST_CASE("mean interval: covers the true mean of normal samples 95 % of the time", "[tune][repeats]") {
  // 4000 intervals of 5 draws from N(10, 2^2): the share that contains 10 is 0.95 up to
  // the binomial spread sqrt(0.95 * 0.05 / 4000) = 0.0034 (3 sigma: 0.0103).
  std::mt19937_64 rng(20261217);
  std::normal_distribution<double> normal(10.0, 2.0);
  int covered = 0;
  const int trials = 4000;
  for (int i = 0; i < trials; ++i) {
    std::vector<double> v(5);
    for (double& x : v) x = normal(rng);
    const MeanInterval m = mean_interval(v);
    covered += (m.lower <= 10.0 && 10.0 <= m.upper) ? 1 : 0;
  }
  const double share = static_cast<double>(covered) / trials;
  CHECK(share > 0.95 - 0.0103);
  CHECK(share < 0.95 + 0.0103);
}

TEST_CASE("mean interval: a method is better only where the intervals separate", "[tune][repeats]") {
  const MeanInterval low = mean_interval({1.0, 1.1, 0.9});
  const MeanInterval high = mean_interval({2.0, 2.1, 1.9});
  const MeanInterval wide = mean_interval({0.0, 3.0, 1.5});
  CHECK(compare_intervals(high, low, /*higher_is_better=*/true) == IntervalOrder::better);
  CHECK(compare_intervals(low, high, true) == IntervalOrder::worse);
  CHECK(compare_intervals(low, high, /*higher_is_better=*/false) == IntervalOrder::better);
  CHECK(compare_intervals(wide, low, true) == IntervalOrder::overlapping);
  CHECK(compare_intervals(high, mean_interval({1.0}), true) == IntervalOrder::overlapping);  // one repeat proves nothing
  CHECK(to_string(IntervalOrder::overlapping) == "overlapping");
}
