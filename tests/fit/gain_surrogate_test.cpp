// The gain-space surrogate of T_inf: the seeded admissible sampler, the
// recovery of known weights, the held-out accuracy of both structures, and the
// `surrogate_reach_time` entry point for the tuner.
#include <catch2/catch.hpp>

#include <array>

#include <cmath>

#include "fit/fixed_time_bound.hpp"
#include "fit/gain_surrogate.hpp"

using namespace smctune;

TEST_CASE("sampled gain sets are admissible, seeded and reproducible", "[fit][surrogate]") {
  const GainSamplingRanges ranges;
  const auto a = sample_admissible_gains(300, 42, ranges);
  const auto b = sample_admissible_gains(300, 42, ranges);
  const auto c = sample_admissible_gains(300, 43, ranges);
  REQUIRE(a.size() == 300);
  CHECK(a[17].k == b[17].k);  // bit-identical for the same seed
  CHECK(a[17].eps1 == b[17].eps1);
  CHECK(a[17].k != c[17].k);
  for (const auto& g : a) {
    CHECK(g.k >= ranges.gain_min);
    CHECK(g.k2 <= ranges.gain_max);
    CHECK(g.alpha1 > 0.0);
    CHECK(g.alpha1 < 1.0);
    CHECK(g.alpha1 + g.alpha2 == Approx(2.0).epsilon(1e-15));
    CHECK(g.beta1 + g.beta2 == Approx(2.0).epsilon(1e-15));
    CHECK(g.eps1 > 0.0);
    CHECK(g.eps2 > 0.0);
    CHECK(std::abs(g.k + g.k1 + g.k2 - g.eps1 - g.eps2) <= 1e-12 * (g.k + g.k1 + g.k2));
  }
  GainSamplingRanges bad;
  bad.beta2_max = 1.2;
  CHECK_THROWS_WITH(sample_admissible_gains(3, 1, bad), Catch::Contains("beta2_min: expected"));
}

TEST_CASE("fit_surrogate recovers known weights from T_inf = c . phi", "[fit][surrogate]") {
  const std::array<double, 3> truth = {0.8, 0.3, 1.1};
  auto make = [&](std::uint64_t seed, std::size_t n) {
    std::vector<GainSample> out;
    for (const auto& g : sample_admissible_gains(n, seed)) {
      const auto phi = surrogate_features(g);
      out.push_back({g, truth[0] * phi[0] + truth[1] * phi[1] + truth[2] * phi[2], 0.0, 0.0});
    }
    return out;
  };
  const SurrogateModel model = fit_surrogate(make(1, 100), make(2, 50));
  for (std::size_t i = 0; i < 3; ++i) CHECK(model.c[i] == Approx(truth[i]).epsilon(1e-9));
  CHECK(model.r2_holdout == Approx(1.0).margin(1e-12));
  CHECK(model.max_rel_error_holdout < 1e-9);
}

TEST_CASE("surrogate on exact T_inf: outer_exact reaches R^2 >= 0.99 held out, printed_22 reported",
          "[fit][surrogate]") {
  const auto train = evaluate_gain_samples(sample_admissible_gains(300, 1));
  const auto holdout = evaluate_gain_samples(sample_admissible_gains(200, 2));
  REQUIRE(train.size() == 300);
  REQUIRE(holdout.size() == 200);
  const SurrogateModel exact_outer = fit_surrogate(train, holdout, SurrogateStructure::outer_exact);
  CHECK(exact_outer.r2_holdout >= 0.99);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(std::isfinite(exact_outer.c[i]));
    REQUIRE(exact_outer.c_standard_error[i].has_value());
  }
  CHECK(exact_outer.c[0] == Approx(1.0).margin(0.1));  // the outer stage is exact already
  const SurrogateModel printed = fit_surrogate(train, holdout, SurrogateStructure::printed_22);
  CHECK(std::isfinite(printed.r2_holdout));
  CHECK(printed.r2_holdout < exact_outer.r2_holdout);  // k, k1 missing from its first term
  WARN("printed_22: c = " << printed.c[0] << ", " << printed.c[1] << ", " << printed.c[2] << "; R2 held out "
                          << printed.r2_holdout << "\nouter_exact: c = " << exact_outer.c[0] << ", " << exact_outer.c[1]
                          << ", " << exact_outer.c[2] << "; R2 held out " << exact_outer.r2_holdout
                          << ", max rel. error " << exact_outer.max_rel_error_holdout);
  // Both fits terminate by a tolerance, not the iteration limit, at a point that meets the
  // optimality conditions of the bounded problem (KKT, checked here from the gradient of
  // sum ((c . phi - t) / t)^2 computed on the training set): a weight > 0 has gradient ~0,
  // a weight held at 0 a gradient >= 0.
  for (const SurrogateModel* m : {&exact_outer, &printed}) {
    INFO(m->termination);
    CHECK(m->termination.find("Termination: CONVERGENCE") != std::string::npos);
    std::array<double, 3> gradient{};
    for (const auto& sample : train) {
      const auto f = surrogate_features(sample.gains, m->structure);
      const double r = (m->c[0] * f[0] + m->c[1] * f[1] + m->c[2] * f[2] - sample.t_inf) / sample.t_inf;
      for (std::size_t i = 0; i < 3; ++i) gradient[i] += 2.0 * r * f[i] / sample.t_inf;
    }
    for (std::size_t i = 0; i < 3; ++i) {
      INFO("c" << i << " = " << m->c[i] << ", gradient " << gradient[i]);
      CHECK(m->c[i] >= 0.0);
      if (m->c[i] > 0.0) CHECK(std::abs(gradient[i]) <= 1e-6 * train.size());
      else CHECK(gradient[i] >= -1e-6 * train.size());
    }
  }
  // The tuner's entry point is the fitted expression.
  const ReachingGains paper;
  const auto phi = surrogate_features(paper, SurrogateStructure::outer_exact);
  CHECK(surrogate_reach_time(exact_outer, paper) ==
        Approx(exact_outer.c[0] * phi[0] + exact_outer.c[1] * phi[1] + exact_outer.c[2] * phi[2]));
  CHECK(surrogate_reach_time(exact_outer, paper) ==
        Approx(*closed_form_supremum(PiecewiseDoublePowerLaw{})).epsilon(0.15));
  ReachingGains bad = paper;
  bad.beta2 = 1.0;
  CHECK_THROWS_AS(surrogate_reach_time(exact_outer, bad), std::invalid_argument);
}
