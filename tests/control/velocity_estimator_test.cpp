// Velocity estimators of a rig (control/velocity_estimator.hpp), each against an
// independent computation: the backward difference against hand-computed values, the
// filtered difference against its transfer function, Levant's differentiator against the
// known derivative of a smooth signal (finite-time convergence, error O(L Ts)).
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <numbers>

#include "control/velocity_estimator.hpp"

using namespace smctune;

namespace {

BasicVelocityEstimator<double> make(VelocityEstimate kind, double Ts, double tau = 5e-3, double L = 1.0) {
  return BasicVelocityEstimator<double>(kind, Ts, tau, 1.5, 1.1, L);
}

}  // namespace

TEST_CASE("difference: (y_k - y_k-1) / Ts from a rest start", "[velocity_estimator]") {
  auto e = make(VelocityEstimate::difference, 0.5);
  e.reset(0.0);
  const double y[] = {0.0, 1.0, 3.0, 6.0, 6.0};
  const double expected[] = {0.0, 2.0, 4.0, 6.0, 0.0};
  for (int k = 0; k < 5; ++k) CHECK(e.update(y[k], 99.0) == expected[k]);
}

TEST_CASE("exact returns the true velocity it is given", "[velocity_estimator]") {
  auto e = make(VelocityEstimate::exact, 1e-3);
  e.reset(0.3);
  CHECK(e.update(0.31, -2.5) == -2.5);
}

TEST_CASE("filtered difference: steady-state sinusoid equals the transfer function's response", "[velocity_estimator]") {
  // H(z) = a (1 - z^-1) / (Ts (1 - (1 - a) z^-1)), a = Ts / (tau + Ts); input sin(w k Ts)
  // gives |H| sin(w k Ts + arg H) once the start transient (1 - a)^k has died out.
  const double Ts = 1e-3, tau = 5e-3, w = 2.0 * std::numbers::pi * 20.0;
  auto e = make(VelocityEstimate::filtered_difference, Ts, tau);
  e.reset(0.0);
  const double a = Ts / (tau + Ts);
  const std::complex<double> zinv = std::exp(std::complex<double>(0.0, -w * Ts));
  const std::complex<double> H = a * (1.0 - zinv) / (Ts * (1.0 - (1.0 - a) * zinv));
  double worst = 0.0;
  for (int k = 0; k <= 4000; ++k) {
    const double v = e.update(std::sin(w * k * Ts), 0.0);
    if (k >= 3000) worst = std::max(worst, std::abs(v - std::abs(H) * std::sin(w * k * Ts + std::arg(H))));
  }
  CHECK(worst < 1e-9 * std::abs(H));
  // And the filter is what it claims: for w Ts << 1, H ~ j w / (1 + j w tau), the
  // derivative through a first-order low-pass of time constant tau (error O(w Ts)).
  CHECK(std::abs(H) == Approx(w / std::sqrt(1.0 + w * tau * w * tau)).epsilon(0.1));
}

TEST_CASE("levant: converges in finite time to y' with error O(L Ts)", "[velocity_estimator]") {
  // y = sin t + 0.5 sin 2t: |y''| <= 1 + 2 = 3; L = 5 bounds it.
  const auto y = [](double t) { return std::sin(t) + 0.5 * std::sin(2.0 * t); };
  const auto dy = [](double t) { return std::cos(t) + std::cos(2.0 * t); };
  const auto worst_after = [&](double Ts, double t_from) {
    auto e = make(VelocityEstimate::levant, Ts, 5e-3, 5.0);
    e.reset(y(0.0));
    double worst = 0.0;
    const long n = std::lround(6.0 / Ts);
    for (long k = 0; k <= n; ++k) {
      const double t = k * Ts;
      const double v = e.update(y(t), 0.0);
      // v_k = z1_k+1 estimates y' at t_k to within the discretisation error.
      if (t >= t_from) worst = std::max(worst, std::abs(v - dy(t)));
    }
    return worst;
  };
  const double e3 = worst_after(1e-3, 2.0), e4 = worst_after(1e-4, 2.0);
  // From a start at z1 = 0 with y'(0) = 2, convergence within 2 s, then |error| <= c L Ts.
  CHECK(e3 < 20.0 * 5.0 * 1e-3);
  CHECK(e4 < 20.0 * 5.0 * 1e-4);
  CHECK(e3 / e4 > 4.0);  // first order in Ts
  // Before convergence the error is large (it is not a trivially passing bound).
  CHECK(worst_after(1e-3, 0.0) > 1.0);
}

TEST_CASE("velocity estimator settings refuse non-positive gains", "[velocity_estimator]") {
  VelocityEstimatorSettings s;
  CHECK_FALSE(s.Validate());
  s.tau = 0.0;
  REQUIRE(s.Validate());
  CHECK(s.Validate()->key == "velocity_tau");
  s = {};
  s.levant_L3 = -1.0;
  REQUIRE(s.Validate());
  CHECK(s.Validate()->key == "levant_L3");
}
