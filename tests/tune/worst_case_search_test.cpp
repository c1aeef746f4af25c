// The worst-case search of `smctune validate` (tune/worst_case_search.hpp) against a
// planted problem: a violation g > 0 only in a corner of volume ~3e-8 of the 4-D unit box
// (u1 u2 u3 u4 > 0.97), which a 1000-point uniform sample misses while the search finds
// it; and Wilson's interval (tune/proportion_interval.hpp) against values computed by
// hand from its formula.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "tune/proportion_interval.hpp"
#include "tune/worst_case_search.hpp"
#include "util/seed_mixing.hpp"

using namespace smctune;

TEST_CASE("worst-case search finds a planted corner that 1000 samples miss", "[validate]") {
  std::size_t calls = 0;
  const auto g = [&](std::span<const double> u) {
    ++calls;
    double product = 1.0;
    for (double v : u) product *= v;
    return product - 0.97;  // > 0 only where u1 u2 u3 u4 > 0.97
  };
  SplitMix64 rng{12345};
  std::vector<std::vector<double>> sample(1000, std::vector<double>(4));
  std::vector<double> values;
  for (auto& p : sample) {
    for (double& v : p) v = rng.uniform();
    values.push_back(g(p));
  }
  std::size_t violations = 0;
  for (double v : values) violations += v > 0.0;
  REQUIRE(violations == 0);  // the sample misses it
  calls = 0;
  const WorstCaseSearchResult r = maximise_over_unit_box(g, 4, sample, values, 300);
  CHECK(r.value > 0.0);                  // the search finds it
  CHECK(r.value == Approx(0.03).margin(1e-3));  // the corner itself, g(1, 1, 1, 1) = 0.03
  CHECK(r.evaluations <= 300);
  CHECK(calls == r.evaluations);
  CHECK(r.found_at > 1000);              // found by the search, not the sample
  CHECK(g(r.worst) == r.value);
}

TEST_CASE("worst-case search is deterministic and keeps the sample's worst when it is best", "[validate]") {
  const auto g = [](std::span<const double> u) { return -std::abs(u[0] - 0.5) - std::abs(u[1] - 0.25); };
  const std::vector<std::vector<double>> sample = {{0.5, 0.25}, {0.1, 0.9}};
  const std::vector<double> values = {g(sample[0]), g(sample[1])};
  const auto a = maximise_over_unit_box(g, 2, sample, values, 50);
  const auto b = maximise_over_unit_box(g, 2, sample, values, 50);
  CHECK(a.worst == b.worst);
  CHECK(a.value == b.value);
  CHECK(a.value == Approx(0.0).margin(1e-12));
  CHECK(a.found_at == 1);  // nothing beats the sample's first point
}

TEST_CASE("a non-finite violation never wins", "[validate]") {
  const auto g = [](std::span<const double> u) { return u[0] > 0.5 ? std::nan("") : u[0]; };
  const std::vector<std::vector<double>> sample = {{0.4}};
  const std::vector<double> values = {0.4};
  const auto r = maximise_over_unit_box(g, 1, sample, values, 40);
  CHECK(std::isfinite(r.value));
  CHECK(r.value <= 0.5);
}

TEST_CASE("Wilson interval: the formula's values", "[validate]") {
  const double z = 1.959963984540054, z2 = z * z;
  const auto none = wilson_interval(0, 1000);
  CHECK(none.estimate == 0.0);
  CHECK(none.lower == 0.0);
  CHECK(none.upper == Approx(z2 / (1000.0 + z2)).epsilon(1e-12));  // 0.00383: not empty at k = 0
  const auto half = wilson_interval(50, 100);
  CHECK(half.lower == Approx(0.40383).epsilon(1e-4));
  CHECK(half.upper == Approx(0.59617).epsilon(1e-4));
  const auto all = wilson_interval(20, 20);
  CHECK(all.upper == 1.0);
  CHECK(all.lower == Approx(20.0 / (20.0 + z2)).epsilon(1e-12));
  CHECK_THROWS_AS(wilson_interval(3, 2), std::invalid_argument);
}
