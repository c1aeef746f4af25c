// Properties of the reaching laws R(s) of (35), (36), (13)/(37), each checked against an
// independent computation (finite differences, limits taken numerically, the paper's
// formulas re-derived here rather than read from the law's own helpers).
#include <catch2/catch.hpp>

#include <ceres/jet.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "control/reaching_gains.hpp"

using namespace smctune;

namespace {
constexpr double below(double x) { return x * (1.0 - 1e-15); }
}  // namespace

TEMPLATE_TEST_CASE("R is odd, zero at 0 and points towards 0", "[reaching_law]", FastPowerLaw,
                   DoublePowerLaw, PiecewiseDoublePowerLaw) {
  const TestType law;  // the paper's gains
  STATIC_REQUIRE(ReachingLaw<TestType>);
  CHECK(law.rate(0.0) == 0.0);
  for (double s : {1e-9, 1e-3, 0.2, 1.0 / std::numbers::e, 0.5, 1.0, 1.5, 7.0, 1e4}) {
    CAPTURE(s);
    CHECK(law.rate(-s) == -law.rate(s));
    CHECK(law.rate(s) > 0.0);
  }
}

TEMPLATE_TEST_CASE("R ~ C s^beta near 0 with beta the declared small-s exponent", "[reaching_law]",
                   FastPowerLaw, DoublePowerLaw, PiecewiseDoublePowerLaw) {
  const TestType law;
  // Local log-log slope d ln R / d ln s at tiny s, by central difference in ln s.
  const double s = 1e-9, d = 1e-3;
  const double slope = (std::log(law.rate(s * std::exp(d))) - std::log(law.rate(s * std::exp(-d)))) / (2 * d);
  CHECK(slope == Approx(law.small_s_exponent()).margin(1e-3));
  // And the far-field slope tends to the declared large-s exponent.
  const double big = 1e12;
  const double far = (std::log(law.rate(big * std::exp(d))) - std::log(law.rate(big * std::exp(-d)))) / (2 * d);
  CHECK(far == Approx(law.large_s_exponent()).margin(2e-2));
}

TEMPLATE_TEST_CASE("rate<Jet> matches rate<double> and its finite-difference slope", "[reaching_law]",
                   FastPowerLaw, DoublePowerLaw, PiecewiseDoublePowerLaw) {
  const TestType law;
  using Jet = ceres::Jet<double, 1>;
  for (double s : {-3.0, -0.7, 0.2, 0.5, 2.5}) {
    CAPTURE(s);
    const Jet out = law.rate(Jet(s, 0));
    CHECK(out.a == law.rate(s));
    const double h = 1e-6 * std::abs(s);
    const double fd = (law.rate(s + h) - law.rate(s - h)) / (2 * h);
    CHECK(out.v[0] == Approx(fd).epsilon(1e-6));
  }
}

TEST_CASE("has_finite_supremum: DPRL and PDPRL fixed-time, FPRL not", "[reaching_law]") {
  CHECK_FALSE(has_finite_supremum(FastPowerLaw{}));
  CHECK(has_finite_supremum(DoublePowerLaw{}));
  CHECK(has_finite_supremum(PiecewiseDoublePowerLaw{}));
}

TEST_CASE("PDPRL is continuous at |s| = 1 exactly when k + k1 + k2 = eps1 + eps2", "[reaching_law]") {
  PiecewiseDoublePowerLaw law;  // paper: 2 + 2 + 6 = 5 + 5
  REQUIRE(law.continuity_residual() == 0.0);
  for (double sign : {1.0, -1.0}) {
    const double outer = law.rate(sign * 1.0);
    const double inner = law.rate(sign * below(1.0));
    CHECK(outer == Approx(inner).epsilon(1e-12));
  }
  // Break the constraint: the jump at 1 is the residual (every power of 1 is 1).
  law.k = 3.0;
  CHECK(law.continuity_residual() == Approx(1.0));
  CHECK(law.rate(1.0) - law.rate(below(1.0)) == Approx(law.continuity_residual()).epsilon(1e-12));
}

TEST_CASE("PDPRL jump at |s| = 1/e is eps1 e^-beta1 + eps2 e^-beta2 - (eps1+eps2) e^-beta2",
          "[reaching_law]") {
  for (const auto& [eps1, eps2, beta1, beta2] :
       {std::array{5.0, 5.0, 1.6, 0.4}, std::array{1.0, 9.0, 1.2, 0.8}, std::array{7.5, 0.5, 1.9, 0.1}}) {
    PiecewiseDoublePowerLaw law;
    law.eps1 = eps1;
    law.eps2 = eps2;
    law.beta1 = beta1;
    law.beta2 = beta2;
    const double x = 1.0 / std::numbers::e;
    const double expected = eps1 * std::exp(-beta1) + eps2 * std::exp(-beta2) - (eps1 + eps2) * std::exp(-beta2);
    const double measured = law.rate(x) - law.rate(below(x));  // outer minus inner limit
    CAPTURE(eps1, eps2, beta1, beta2);
    CHECK(measured == Approx(expected).epsilon(1e-9));
    CHECK(law.jump_at_inv_e() == Approx(expected).epsilon(1e-12));
    CHECK(measured < 0.0);  // beta1 > beta2: the outer piece is slower at 1/e
    CHECK(law.rate(-x) - law.rate(-below(x)) == Approx(-expected).epsilon(1e-9));  // odd
  }
}

TEST_CASE("with_reaching_law dispatches the runtime kind to the matching law", "[reaching_law]") {
  ReachingGains gains;
  gains.k = 1.5;
  gains.k1 = 2.5;
  gains.k2 = 4.0;
  gains.r = 1.8;
  gains.r1 = 0.3;
  const double s = 2.0;
  CHECK(with_reaching_law(LawKind::fprl, gains, [&](const auto& law) { return law.rate(s); }) ==
        Approx(1.5 * s + 4.0 * std::pow(s, 0.3)));
  CHECK(with_reaching_law(LawKind::dprl, gains, [&](const auto& law) { return law.rate(s); }) ==
        Approx(2.5 * std::pow(s, 1.8) + 4.0 * std::pow(s, 0.3)));
  CHECK(with_reaching_law(LawKind::pdprl, gains, [&](const auto& law) { return law.rate(s); }) ==
        Approx(2.5 * std::pow(s, 0.3) + 4.0 * std::pow(s, 1.7) + 1.5 * s));
  CHECK(to_string(LawKind::pdprl) == "pdprl");
}
