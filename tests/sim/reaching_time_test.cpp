// Reaching time T(s0) = int_0^|s0| ds/R(s) of s' = -R(s) (Section 2.1.2, Fig. 4):
// quadrature against closed forms derived here, against the rk4 simulation of the 1-D
// dynamics, and the fixed-time / logarithmic behaviour of the supremum.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sim/reaching_time.hpp"

using namespace smctune;

TEMPLATE_TEST_CASE("quadrature and rk4 simulation agree within 1e-3 (paper gains)", "[reaching_time]",
                   FastPowerLaw, DoublePowerLaw, PiecewiseDoublePowerLaw) {
  const TestType law;  // k=2, k1=2, k2=6, eps1=eps2=5, alpha=.3/1.7, beta=1.6/.4, r=2, r1=.4
  for (double s0 : {0.1, 1.0, 5.0, 50.0, 1000.0}) {
    CAPTURE(s0);
    const double exact = reaching_time_quadrature(law, s0);
    const double simulated = reaching_time_simulated(law, s0);
    CHECK(exact > 0.0);
    CHECK(std::abs(simulated - exact) <= 1e-3 * exact);
    CHECK(reaching_time_quadrature(law, -s0) == exact);  // R odd
  }
  CHECK(reaching_time_quadrature(law, 0.0) == 0.0);
}

TEMPLATE_TEST_CASE("T(s0) is increasing in s0 across the breakpoints", "[reaching_time]", FastPowerLaw,
                   DoublePowerLaw, PiecewiseDoublePowerLaw) {
  const TestType law;
  double previous = 0.0;
  for (double s0 = 1e-4; s0 < 1e5; s0 *= 1.37) {
    const double t = reaching_time_quadrature(law, s0);
    CHECK(t > previous);
    previous = t;
  }
}

TEST_CASE("FPRL quadrature matches its closed form ln(1 + (k/k2) s0^(1-r1)) / (k(1-r1))",
          "[reaching_time]") {
  // w = s^(1-r1) turns ds/(k s + k2 s^r1) into dw/((1-r1)(k w + k2)).
  const FastPowerLaw law{1.3, 4.2, 0.35};
  for (double s0 : {1e-3, 0.3, 1.0, 42.0, 1e6}) {
    const double closed = std::log1p(law.k / law.k2 * std::pow(s0, 1 - law.r1)) / (law.k * (1 - law.r1));
    CHECK(reaching_time_quadrature(law, s0) == Approx(closed).epsilon(1e-10));
  }
}

TEST_CASE("DPRL with r + r1 = 2 matches arctan(sqrt(k1/k2) s0^(1-r1)) / (sqrt(k1 k2)(1-r1))",
          "[reaching_time]") {
  // u = s^(1-r1): ds/(k1 s^(2-r1) + k2 s^r1) = du/((1-r1)(k1 u^2 + k2)).
  const DoublePowerLaw law{2.0, 6.0, 1.6, 0.4};
  const double scale = std::sqrt(law.k1 * law.k2) * (1 - law.r1);
  for (double s0 : {1e-3, 0.5, 1.0, 3.0, 1e6}) {
    const double closed = std::atan(std::sqrt(law.k1 / law.k2) * std::pow(s0, 1 - law.r1)) / scale;
    CHECK(reaching_time_quadrature(law, s0) == Approx(closed).epsilon(1e-10));
  }
  CHECK(*reaching_time_supremum(law) == Approx(std::numbers::pi / (2 * scale)).epsilon(1e-10));
}

TEST_CASE("DPRL supremum matches the Beta-function closed form for any r > 1 > r1", "[reaching_time]") {
  // int_0^inf ds/(a s^r + b s^q) = (b/a)^((1-q)/m) / b * pi / (m sin(pi (1-q)/m)), m = r - q.
  for (const auto& [a, b, r, q] : {std::array{2.0, 6.0, 2.0, 0.4}, std::array{0.7, 3.0, 3.5, 0.8},
                                   std::array{9.0, 0.5, 1.2, 0.1}}) {
    const DoublePowerLaw law{a, b, r, q};
    const double m = r - q;
    const double closed = std::pow(b / a, (1 - q) / m) / b * std::numbers::pi / (m * std::sin(std::numbers::pi * (1 - q) / m));
    CAPTURE(a, b, r, q);
    REQUIRE(reaching_time_supremum(law).has_value());
    CHECK(*reaching_time_supremum(law) == Approx(closed).epsilon(1e-9));
  }
}

TEST_CASE("PDPRL pieces match their closed forms (19) and the arctan form of (17)", "[reaching_time]") {
  const PiecewiseDoublePowerLaw law;  // beta1 = 2 - beta2
  const double k4 = law.eps1 + law.eps2;
  // Inner piece |s| < 1/e: R = (eps1+eps2) s^beta2, T = a^(1-beta2)/((eps1+eps2)(1-beta2)).
  for (double a : {1e-6, 0.01, 0.2, 0.36}) {
    CHECK(reaching_time_quadrature(law, a) == Approx(std::pow(a, 1 - law.beta2) / (k4 * (1 - law.beta2))).epsilon(1e-10));
  }
  // Middle piece 1/e -> s0 <= 1 with u = s^(1-beta2): arctan difference / (sqrt(eps1 eps2)(1-beta2)).
  const double ratio = std::sqrt(law.eps1 / law.eps2);
  const double t_inner = std::exp(law.beta2 - 1) / (k4 * (1 - law.beta2));
  for (double s0 : {0.5, 0.9, 1.0}) {
    const double middle = (std::atan(ratio * std::pow(s0, 1 - law.beta2)) - std::atan(ratio * std::exp(law.beta2 - 1))) /
                          (std::sqrt(law.eps1 * law.eps2) * (1 - law.beta2));
    CHECK(reaching_time_quadrature(law, s0) == Approx(t_inner + middle).epsilon(1e-10));
  }
}

TEST_CASE("fixed-time: PDPRL and DPRL suprema finite, PDPRL sup = T(1e6) within 1e-3", "[reaching_time]") {
  const PiecewiseDoublePowerLaw pdprl;
  const auto sup = reaching_time_supremum(pdprl);
  REQUIRE(sup.has_value());
  const double t_far = reaching_time_quadrature(pdprl, 1e6);
  CHECK(*sup >= t_far);
  CHECK(std::abs(*sup - t_far) <= 1e-3 * *sup);
  // The tail int_1e6^inf ds/R is below int ds/(k2 s^alpha2) = 1e6^(1-alpha2)/(k2(alpha2-1)).
  CHECK(*sup - t_far <= std::pow(1e6, 1 - pdprl.alpha2) / (pdprl.k2 * (pdprl.alpha2 - 1)) * (1 + 1e-6));
  const DoublePowerLaw dprl;
  REQUIRE(reaching_time_supremum(dprl).has_value());
  CHECK(*reaching_time_supremum(dprl) >= reaching_time_quadrature(dprl, 1e6));
}

TEST_CASE("FPRL has no supremum: T(10 s0) - T(s0) -> ln(10)/k", "[reaching_time]") {
  const FastPowerLaw law;
  CHECK_FALSE(reaching_time_supremum(law).has_value());
  double previous_gap = 0.0;
  for (double s0 : {1.0, 1e2, 1e4, 1e6, 1e8}) {
    const double gap = reaching_time_quadrature(law, 10 * s0) - reaching_time_quadrature(law, s0);
    CAPTURE(s0, gap);
    CHECK(gap > previous_gap);  // approaches ln(10)/k from below
    previous_gap = gap;
  }
  CHECK(previous_gap == Approx(std::log(10.0) / law.k).epsilon(1e-3));
}

TEST_CASE("rk4 simulation handles the stiff far field of DPRL at s0 = 1e6", "[reaching_time]") {
  const DoublePowerLaw law;
  const ReachingSimulation run = simulate_reaching(law, 1e6);
  CHECK(run.final_s < 1e-12);
  CHECK(run.steps < 100000);
  CHECK(run.time == Approx(reaching_time_quadrature(law, 1e6)).epsilon(1e-6));
}

TEST_CASE("type-erased entry points agree with the static laws", "[reaching_time]") {
  ReachingGains gains;
  const ReachingTimeReport report = reaching_time_report(LawKind::pdprl, gains, 5.0);
  CHECK(report.exact == reaching_time_quadrature(PiecewiseDoublePowerLaw{}, 5.0));
  CHECK(report.simulated == reaching_time_simulated(PiecewiseDoublePowerLaw{}, 5.0));
  CHECK(report.sup == reaching_time_supremum(PiecewiseDoublePowerLaw{}));
  CHECK_FALSE(reaching_time_report(LawKind::fprl, gains, 5.0).sup.has_value());
  CHECK(reaching_time_quadrature(LawKind::dprl, gains, 5.0) == reaching_time_quadrature(DoublePowerLaw{}, 5.0));
}

TEST_CASE("bad input throws std::invalid_argument naming the key", "[reaching_time]") {
  const PiecewiseDoublePowerLaw law;
  CHECK_THROWS_WITH(reaching_time_quadrature(law, std::nan("")), Catch::Contains("s0: expected"));
  CHECK_THROWS_AS(reaching_time_simulated(law, INFINITY), std::invalid_argument);
  const FastPowerLaw not_finite_time{2.0, 6.0, 1.2};  // r1 > 1: T(s0) infinite
  CHECK_THROWS_WITH(reaching_time_quadrature(not_finite_time, 1.0), Catch::Contains("law: expected"));
  const FastPowerLaw negative_gain{-5.0, 1.0, 0.4};  // R < 0 for large s
  CHECK_THROWS_WITH(reaching_time_quadrature(negative_gain, 100.0), Catch::Contains("law: R("));
  ReachingSimulationOptions options;
  options.eta = 0.0;
  CHECK_THROWS_WITH(reaching_time_simulated(law, 1.0, options), Catch::Contains("eta: expected"));
}
