// Plants in form (1)-(4): energy conservation of the unforced plants, the power balance
// dE/dt = u x4 that fixes the sign convention of (33), (33) against the classic
// cart-pole equations written independently, and the rotary pendulum's terms against
// Lagrange's equations built numerically from the 3-D motion of its rod.
#include <catch2/catch.hpp>

#include <cmath>

#include <Eigen/Dense>

#include "model/cart_pendulum.hpp"
#include "model/furuta_pendulum.hpp"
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

TEMPLATE_TEST_CASE("unforced plant conserves its mechanical energy", "[plant][energy]", CartPendulum, OverheadCrane,
                   FurutaPendulum) {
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
                   CartPendulum, OverheadCrane, FurutaPendulum) {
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

namespace {

// The rotary pendulum from its geometry alone (nothing of model/furuta_pendulum.hpp): the
// arm turns by theta about the vertical; the rod, pivoted at the arm's tip (radius Lr),
// leans by alpha from upright in the plane normal to the arm. A point at distance r
// along the rod is at
//   p = Lr (cos theta, sin theta, 0) + r sin alpha (-sin theta, cos theta, 0) + r cos alpha (0, 0, 1).
struct RodGeometry {
  double g, L, m1, Lr, Jr;
  Eigen::Vector3d point(double alpha, double theta, double r) const {
    return Lr * Eigen::Vector3d(std::cos(theta), std::sin(theta), 0.0) +
           r * std::sin(alpha) * Eigen::Vector3d(-std::sin(theta), std::cos(theta), 0.0) +
           r * std::cos(alpha) * Eigen::Vector3d(0.0, 0.0, 1.0);
  }
  // Two-point Gauss-Legendre over the rod [0, 2L] (exact: |p'|^2 and z are polynomials of
  // degree 2 and 1 in r): nodes and the mass each stands for.
  std::array<std::pair<double, double>, 2> rod_nodes() const {
    const double h = 1.0 / std::sqrt(3.0);
    return {{{L * (1.0 - h), 0.5 * m1}, {L * (1.0 + h), 0.5 * m1}}};
  }
  // Kinetic energy at q = (alpha, theta), qd = (alpha', theta'): point velocities by a
  // five-point difference of the positions along qd (truncation ~ h^4, rounding ~ 1e-13).
  double kinetic(const Eigen::Vector2d& q, const Eigen::Vector2d& qd) const {
    const double h = 1e-3;
    double T = 0.5 * Jr * qd[1] * qd[1];
    for (const auto& [r, m] : rod_nodes()) {
      const auto at = [&](double k) -> Eigen::Vector3d { return point(q[0] + k * h * qd[0], q[1] + k * h * qd[1], r); };
      const Eigen::Vector3d v = (-at(2) + 8.0 * at(1) - 8.0 * at(-1) + at(-2)) / (12.0 * h);
      T += 0.5 * m * v.squaredNorm();
    }
    return T;
  }
  double potential(const Eigen::Vector2d& q) const {
    double V = 0.0;
    for (const auto& [r, m] : rod_nodes()) V += m * g * point(q[0], q[1], r).z();
    return V;
  }
  // T = 1/2 qd' M qd: M by polarisation of the quadratic form.
  Eigen::Matrix2d mass(const Eigen::Vector2d& q) const {
    const Eigen::Vector2d e0(1.0, 0.0), e1(0.0, 1.0);
    Eigen::Matrix2d M;
    M(0, 0) = 2.0 * kinetic(q, e0);
    M(1, 1) = 2.0 * kinetic(q, e1);
    M(0, 1) = M(1, 0) = kinetic(q, e0 + e1) - kinetic(q, e0) - kinetic(q, e1);
    return M;
  }
  // Lagrange: M qdd = Q - Mdot qd + dT/dq - dV/dq, Q = (0, tau); derivatives in q by
  // five-point differences.
  Eigen::Vector2d accelerations(const Eigen::Vector2d& q, const Eigen::Vector2d& qd, double tau) const {
    const double h = 1e-3;
    const auto d = [&](const auto& f, int k) {
      Eigen::Vector2d e = Eigen::Vector2d::Zero();
      e[k] = h;
      using Value = decltype(f(q));  // evaluated, not an expression of temporaries
      const Value difference = -f(q + 2.0 * e) + 8.0 * f(q + e) - 8.0 * f(q - e) + f(q - 2.0 * e);
      return Value(difference / (12.0 * h));
    };
    Eigen::Matrix2d Mdot = Eigen::Matrix2d::Zero();
    Eigen::Vector2d dT, dV;
    for (int k = 0; k < 2; ++k) {
      Mdot += d([&](const Eigen::Vector2d& x) -> Eigen::Matrix2d { return mass(x); }, k) * qd[k];
      dT[k] = d([&](const Eigen::Vector2d& x) { return kinetic(x, qd); }, k);
      dV[k] = d([&](const Eigen::Vector2d& x) { return potential(x); }, k);
    }
    const Eigen::Vector2d Q(0.0, tau);
    return mass(q).lu().solve(Q - Mdot * qd + dT - dV);
  }
};

}  // namespace

TEST_CASE("rotary pendulum terms equal Lagrange's equations of its rod and arm", "[plant]") {
  // Form (1)-(4) with x1 = alpha, x3 = -theta, u = -tau (model/furuta_pendulum.hpp).
  const RodGeometry geo{9.8, 0.15, 0.1, 0.2, 0.005};
  const FurutaPendulum plant({geo.g, geo.L, geo.m1, geo.Lr, geo.Jr});
  for (double alpha : {-1.1, -0.2, 0.0, 0.4, 1.3}) {
    for (const auto& [alpha_dot, theta_dot] : {std::pair{0.0, 0.0}, std::pair{1.5, -2.0}, std::pair{-0.7, 3.1}}) {
      for (double tau : {-0.3, 0.0, 0.05}) {
        const Eigen::Vector2d qdd = geo.accelerations({alpha, 0.4}, {alpha_dot, theta_dot}, tau);
        const double u = -tau;
        const auto t = plant.terms(std::array<double, 4>{alpha, alpha_dot, -0.4, -theta_dot});
        INFO("alpha = " << alpha << ", alpha' = " << alpha_dot << ", theta' = " << theta_dot << ", tau = " << tau);
        CHECK(t.f1 + t.b1 * u == Approx(qdd[0]).epsilon(1e-7).margin(1e-7));
        CHECK(t.f2 + t.b2 * u == Approx(-qdd[1]).epsilon(1e-7).margin(1e-7));  // x3 = -theta
      }
    }
  }
  // b1 != 0 where the form holds (|x1| < pi/2), and b1, b2 > 0 like (33)'s.
  for (double alpha : {-1.5, 0.0, 1.5}) {
    const auto t = plant.terms(std::array<double, 4>{alpha, 0.0, 0.0, 0.0});
    CHECK(t.b1 > 0.0);
    CHECK(t.b2 > 0.0);
  }
}
