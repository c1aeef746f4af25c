// The fixed-time analysis (14)-(22) of the PDPRL: each analytic term against quadrature
// of its own sub-problem, the closed-form supremum against the quadrature supremum, and
// the corrected (22) as a true bound on a seeded sample of admissible gain sets.
#include <catch2/catch.hpp>

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <cmath>
#include <numbers>

#include "fit/fixed_time_bound.hpp"
#include "fit/gain_surrogate.hpp"
#include "sim/reaching_time.hpp"

using namespace smctune;

TEST_CASE("(15) is the exact time s0 -> 1 of (14) s' = -k2 s^alpha2 - k s, below (21)", "[fit][bound]") {
  const PiecewiseDoublePowerLaw law;
  using boost::math::quadrature::gauss_kronrod;
  double previous = 0.0;
  for (double s0 : {1.5, 4.0, 30.0, 1e3}) {
    const auto f = [&](double s) { return 1.0 / (law.k2 * std::pow(s, law.alpha2) + law.k * s); };
    const double quad = gauss_kronrod<double, 61>::integrate(f, 1.0, s0, 20, 1e-13);
    const double t1 = bound_term_15(law, s0);
    CAPTURE(s0);
    CHECK(t1 == Approx(quad).epsilon(1e-10));
    CHECK(t1 < 1.0 / (law.k2 * (law.alpha2 - 1.0)));  // (21)
    CHECK(t1 > previous);
    // Dropping k1 s^alpha1 makes (15) an upper bound of the true outer time.
    CHECK(t1 > reaching_time_quadrature(law, s0) - reaching_time_quadrature(law, 1.0));
    previous = t1;
  }
  CHECK(bound_term_15(law, 0.5) == 0.0);
}

TEST_CASE("(17) and (19) are the exact middle and inner stage times", "[fit][bound]") {
  const PiecewiseDoublePowerLaw law;
  const double inv_e = 1.0 / std::numbers::e;
  const double t_inner = reaching_time_quadrature(law, inv_e);
  CHECK(bound_term_19(law, inv_e) == Approx(t_inner).epsilon(1e-10));
  CHECK(bound_term_19(law, 0.1) == Approx(reaching_time_quadrature(law, 0.1)).epsilon(1e-10));
  for (double s : {0.5, 0.8, 1.0}) {
    CAPTURE(s);
    CHECK(bound_term_17(law, s) == Approx(reaching_time_quadrature(law, s) - t_inner).epsilon(1e-9));
  }
  CHECK(bound_term_17(law, 0.2) == 0.0);
}

TEST_CASE("(15) + (17) + (19) is exact up to s0 = 1 and an upper bound beyond", "[fit][bound]") {
  const PiecewiseDoublePowerLaw law;
  for (double s0 = 1e-3; s0 < 1e6; s0 *= 1.9) {
    CAPTURE(s0);
    const double exact = reaching_time_quadrature(law, s0);
    if (s0 <= 1.0) CHECK(staged_bound(law, s0) == Approx(exact).epsilon(1e-9));
    else CHECK(staged_bound(law, s0) > exact);
    CHECK(staged_bound(law, s0) <= fixed_time_bound(law).piecewise_exact * (1 + 1e-12));
  }
}

TEST_CASE("(22) as printed and corrected, paper gains", "[fit][bound]") {
  const FixedTimeBound b = fixed_time_bound(PiecewiseDoublePowerLaw{});
  const double pi = std::numbers::pi;
  // Literal print: (1/k4)(1-beta2) + (1/k2)(alpha2-1) + (pi/2) sqrt(k3 k4)(1-beta2).
  CHECK(b.printed_22 == Approx(0.6 / 10.0 + 0.7 / 6.0 + pi / 2.0 * 5.0 * 0.6).epsilon(1e-12));
  // docs/corrections.md: 1/(k2(alpha2-1)) + pi/(2 sqrt(eps1 eps2)(1-beta2)) + 1/((eps1+eps2)(1-beta2)).
  CHECK(b.corrected_22 == Approx(1.0 / (6.0 * 0.7) + pi / (2.0 * 5.0 * 0.6) + 1.0 / (10.0 * 0.6)).epsilon(1e-12));
  const double sup = *reaching_time_supremum(PiecewiseDoublePowerLaw{});
  REQUIRE(b.supremum.has_value());
  CHECK(*b.supremum == Approx(sup).epsilon(1e-10));
  CHECK(sup <= b.piecewise_exact);
  CHECK(b.piecewise_exact <= b.corrected_22);
  CHECK(b.corrected_22 < b.printed_22);  // the print is loose by a factor ~13 here
}

TEST_CASE("closed-form supremum equals the quadrature supremum (both signs of k^2 - 4 k1 k2)",
          "[fit][bound]") {
  PiecewiseDoublePowerLaw law;
  for (const auto& [k, k1, k2] : {std::array{2.0, 2.0, 6.0}, std::array{12.0, 1.0, 2.0}, std::array{4.0, 2.0, 2.0}}) {
    law.k = k;
    law.k1 = k1;
    law.k2 = k2;
    law.eps1 = 0.3 * (k + k1 + k2);
    law.eps2 = k + k1 + k2 - law.eps1;
    CAPTURE(k, k1, k2, k * k - 4 * k1 * k2);
    REQUIRE(closed_form_supremum(law).has_value());
    CHECK(*closed_form_supremum(law) == Approx(*reaching_time_supremum(law)).epsilon(1e-10));
  }
  law.alpha1 = 0.5;  // alpha1 + alpha2 != 2: no closed form for the outer stage
  CHECK_FALSE(closed_form_supremum(law).has_value());
}

TEST_CASE("the corrected (22) bounds the exact supremum on 250 seeded admissible gain sets",
          "[fit][bound]") {
  const std::vector<GainSample> samples = evaluate_gain_samples(sample_admissible_gains(250, 20261214));
  REQUIRE(samples.size() == 250);
  for (const auto& s : samples) {
    const auto law = make_piecewise_double_power_law(s.gains);
    REQUIRE(std::abs(law.continuity_residual()) <= 1e-12 * (law.k + law.k1 + law.k2));
    const FixedTimeBound b = fixed_time_bound(law);
    CHECK(s.t_inf <= s.corrected_22);
    CHECK(s.t_inf <= b.piecewise_exact * (1 + 1e-12));
    CHECK(*b.supremum == Approx(s.t_inf).epsilon(1e-9));
  }
  const BoundTightness t = bound_tightness(samples);
  CHECK(t.violations == 0);
  CHECK(t.min_ratio >= 1.0);
  WARN("corrected (22) / exact sup over 250 sets: min " << t.min_ratio << ", mean " << t.mean_ratio << ", max "
                                                         << t.max_ratio);
}

TEST_CASE("the bound refuses gains outside the fixed-time analysis", "[fit][bound]") {
  PiecewiseDoublePowerLaw law;
  law.beta1 = 1.5;
  CHECK_THROWS_WITH(fixed_time_bound(law), Catch::Contains("beta1: expected"));
  law = {};
  law.eps2 = -1.0;
  CHECK_THROWS_WITH(fixed_time_bound(law), Catch::Contains("eps2: expected"));
  CHECK_THROWS_WITH(bound_term_15(PiecewiseDoublePowerLaw{}, std::nan("")), Catch::Contains("s0: expected"));
}
