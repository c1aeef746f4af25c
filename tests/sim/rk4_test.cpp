// RK4 (sim/rk4.hpp) converges at fourth order on a smooth system with a known solution.
#include <catch2/catch.hpp>

#include <cmath>

#include "sim/rk4.hpp"

namespace {

// y1' = y2, y2' = -y1 + cos(2t): forced harmonic oscillator with y(0) = (1, 0);
// exact y1 = (4/3) cos t - (1/3) cos 2t (undetermined coefficients).
double error_at_end(double h) {
  const auto f = [](double t, const std::array<double, 2>& y) { return std::array<double, 2>{y[1], -y[0] + std::cos(2 * t)}; };
  std::array<double, 2> y{1.0, 0.0};
  const int n = static_cast<int>(std::lround(2.0 / h));
  for (int i = 0; i < n; ++i) y = smctune::rk4_step(f, i * h, y, h);
  const double t = n * h;
  return std::abs(y[0] - ((4.0 / 3.0) * std::cos(t) - (1.0 / 3.0) * std::cos(2 * t)));
}

}  // namespace

TEST_CASE("RK4 global error falls as h^4", "[rk4]") {
  double previous = error_at_end(0.1);
  for (double h : {0.05, 0.025, 0.0125}) {
    const double e = error_at_end(h);
    const double order = std::log2(previous / e);
    INFO("h = " << h << " error " << e << " observed order " << order);
    CHECK(order == Approx(4.0).margin(0.15));
    previous = e;
  }
}

TEST_CASE("rk4_step_from with the true first stage equals rk4_step", "[rk4]") {
  const auto f = [](double t, const std::array<double, 1>& y) { return std::array<double, 1>{std::sin(t) * y[0]}; };
  const std::array<double, 1> y{0.7};
  CHECK(smctune::rk4_step(f, 0.3, y, 0.01)[0] == smctune::rk4_step_from(f, 0.3, y, 0.01, f(0.3, y))[0]);
}
