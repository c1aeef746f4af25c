// Plants in form (1)-(4): energy conservation of the unforced plants, the power balance
// dE/dt = u x4 that fixes the sign convention of (33), and (33) against the classic
// cart-pole equations written independently.
#include <catch2/catch.hpp>

#include <cmath>

#include "model/cart_pendulum.hpp"
#include "model/overhead_crane.hpp"
#include "sim/rk4.hpp"

using namespace smctune;

namespace {

template <class Plant>
std::array<double, 4> rhs(const Plant& plant, const std::array<double, 4>& x, double u) {
  const auto t = plant.terms(x);
  return {x[1], t.f1 + t.b1 * u, x[3], t.f2 + t.b2 * u};
}

}  // namespace

TEMPLATE_TEST_CASE("unforced plant conserves its mechanical energy", "[plant][energy]", CartPendulum, OverheadCrane) {
  const TestType plant;
  // Large swings with velocities in every channel (the crane's angle stays below pi/2).
  const std::array<double, 4> starts[] = {{0.3, 0.0, 0.0, 0.0}, {-1.0, 0.5, 0.2, -0.3}, {0.8, -1.2, 0.0, 0.7}};
  for (const auto& x0 : starts) {
    std::array<double, 4> x = x0;
    const double e0 = plant.energy(x);
    const auto f = [&](double, const std::array<double, 4>& y) { return rhs(plant, y, 0.0); };
    double worst = 0.0;
    const double h = 1e-3;
    for (int i = 0; i < 2000; ++i) {  // 2 s
      x = rk4_step(f, i * h, x, h);
      worst = std::max(worst, std::abs(plant.energy(x) - e0));
    }
    INFO("x0 = " << x0[0] << "," << x0[1] << "," << x0[2] << "," << x0[3] << " E0 = " << e0);
    CHECK(worst < 1e-9 * std::max(1.0, std::abs(e0)));
  }
}

TEMPLATE_TEST_CASE("power balance dE/dt = u x4 (the input works on the actuated coordinate)", "[plant][energy]",
                   CartPendulum, OverheadCrane) {
  // For the cart-pendulum u = -F and x3 = -X, so the force's power F X' equals u x4: this
  // pins down the sign convention docs/model.md states for (33).
  const TestType plant;
  const std::array<double, 4> x{0.4, -0.7, 0.1, 0.9};
  const double u = 3.0;
  const auto dx = rhs(plant, x, u);
  const double eps = 1e-6;
  std::array<double, 4> xp, xm;
  for (int i = 0; i < 4; ++i) {
    xp[i] = x[i] + eps * dx[i];
    xm[i] = x[i] - eps * dx[i];
  }
  const double dE = (plant.energy(xp) - plant.energy(xm)) / (2 * eps);
  CHECK(dE == Approx(u * x[3]).epsilon(1e-7));
}

TEST_CASE("(33) equals the classic cart-pole with the cart axis and force reversed", "[plant]") {
  // Classic form (Barto, Sutton, Anderson 1983; Slotine and Li): pole half-length l,
  // masses m (pole), M (cart), force F, cart position X:
  //   th'' = [g sin th - cos th (F + m l th'^2 sin th)/(M+m)] / (l (4/3 - m cos^2 th/(M+m)))
  //   X''  = [F + m l (th'^2 sin th - th'' cos th)] / (M+m)
  const CartPendulumParams p;
  const CartPendulum plant(p);
  for (double th : {-1.2, -0.3, 0.0, 0.5, 1.1}) {
    for (double u : {-7.0, 0.0, 2.5}) {
      const double thd = 0.8, F = -u, mt = p.m1 + p.m2;
      const double s = std::sin(th), c = std::cos(th);
      const double temp = (F + p.m1 * p.L * thd * thd * s) / mt;
      const double thdd = (p.g * s - c * temp) / (p.L * (4.0 / 3.0 - p.m1 * c * c / mt));
      const double Xdd = temp - p.m1 * p.L * thdd * c / mt;
      const auto t = plant.terms(std::array<double, 4>{th, thd, 0.3, -0.2});
      CHECK(t.f1 + t.b1 * u == Approx(thdd).epsilon(1e-12).margin(1e-12));
      CHECK(t.f2 + t.b2 * u == Approx(-Xdd).epsilon(1e-12).margin(1e-12));  // x3 = -X
    }
  }
}
