// The DTSMC control law enforces s1' = -R(s1) (the corrected (29) of docs/corrections.md), checked by
// differentiating s1 along the plant's own vector field; the exact z' mode detects an
// ill-posed algebraic loop.
#include <catch2/catch.hpp>

#include <cmath>

#include "control/decoupled_terminal_smc.hpp"
#include "control/reaching_gains.hpp"
#include "model/cart_pendulum.hpp"

using namespace smctune;

namespace {

// s1 as a function of the state only: (5)-(8) written out again, independently of
// control/sliding_surfaces.hpp.
double s1_of(const SurfaceParams& sp, const std::array<double, 4>& x) {
  const double s2 = sp.lambda2 * std::pow(std::abs(x[2]), sp.gamma2) * (x[2] > 0 ? 1 : -1) + x[3];
  const double z = sp.p * std::clamp(s2 / sp.phi_s, -1.0, 1.0);
  const double e = x[0] - z;
  return sp.lambda1 * std::pow(std::abs(e), sp.gamma1) * (e > 0 ? 1 : -1) + x[1];
}

template <class Controller>
double s1_rate_along_flow(const Controller& ctrl, const CartPendulum& plant, const std::array<double, 4>& x, double d) {
  const auto terms = plant.terms(x);
  const ControlOutput out = ctrl.compute(x, terms, d);
  REQUIRE_FALSE(out.singular);
  const std::array<double, 4> dx{x[1], terms.f1 + terms.b1 * out.u + d, x[3], terms.f2 + terms.b2 * out.u};
  const double h = 1e-7;
  std::array<double, 4> xp, xm;
  for (int i = 0; i < 4; ++i) {
    xp[i] = x[i] + h * dx[i];
    xm[i] = x[i] - h * dx[i];
  }
  return (s1_of(ctrl.surfaces, xp) - s1_of(ctrl.surfaces, xm)) / (2 * h);
}

}  // namespace

TEST_CASE("exact z' mode gives s1' = -R(s1) inside the boundary layer", "[controller]") {
  const CartPendulum plant;
  const SurfaceParams sp{5.0, 0.8, 1.3, 1.4, 0.3, 10.0};  // |s2| < phi_s below: z' matters
  const DecoupledTerminalSmc<PiecewiseDoublePowerLaw, ZdotMode::exact> ctrl{sp, PiecewiseDoublePowerLaw{}};
  for (const std::array<double, 4>& x : {std::array<double, 4>{-0.6, 0.2, 0.3, -0.4}, {0.2, -1.0, -0.5, 0.8},
                                         {0.05, 0.01, 0.02, 0.0}, {-0.9, 1.5, 1.0, 1.0}}) {
    const double d = 0.13;  // known disturbance, compensated exactly with d_hat = d
    const double s1 = s1_of(sp, x);
    INFO("s1 = " << s1);
    CHECK(s1_rate_along_flow(ctrl, plant, x, d) == Approx(-ctrl.law.rate(s1)).epsilon(1e-5).margin(1e-6));
  }
}

TEST_CASE("neglect mode equals exact mode where z is saturated (q = 0)", "[controller]") {
  const CartPendulum plant;
  const SurfaceParams sp{5.0, 0.8, 1.05, 1.05, 0.6, 0.5};
  const std::array<double, 4> x{-0.5, 0.3, 2.0, 1.0};  // s2 = 0.8 * 2^1.05 + 1 > phi_s
  const DecoupledTerminalSmc<FastPowerLaw, ZdotMode::neglect> neglect{sp, FastPowerLaw{}};
  const DecoupledTerminalSmc<FastPowerLaw, ZdotMode::exact> exact{sp, FastPowerLaw{}};
  const auto terms = plant.terms(x);
  CHECK(neglect.compute(x, terms, 0.0).u == Approx(exact.compute(x, terms, 0.0).u).epsilon(1e-14));
  CHECK(s1_rate_along_flow(neglect, plant, x, 0.0) == Approx(-neglect.law.rate(s1_of(sp, x))).epsilon(1e-5));
}

TEST_CASE("the printed sign of (29) would drive s1 away: the implemented law has the leading minus", "[controller]") {
  const CartPendulum plant;
  const DecoupledTerminalSmc<DoublePowerLaw, ZdotMode::neglect> ctrl{SurfaceParams{}, DoublePowerLaw{}};
  const std::array<double, 4> x{0.0, 2.0, 0.0, 0.0};  // s1 = 2 > 0, z = 0
  const auto terms = plant.terms(x);
  const double u = ctrl.compute(x, terms, 0.0).u;
  CHECK(u < 0.0);  // b1 > 0 here: pushing s1 down needs negative u
  CHECK(s1_rate_along_flow(ctrl, plant, x, 0.0) < 0.0);
}

TEST_CASE("exact z' mode reports a singular algebraic loop", "[controller]") {
  // At x1 = -60 deg, rest, p/phi_s = 0.2: c q b2 / b1 = 5.26 * 0.2 * 1.33 = 1.40 > 1, the denominator
  // b1 - c q b2 has lost b1's sign.
  const CartPendulum plant;
  const SurfaceParams sp{5.0, 0.8, 1.05, 1.05, 0.6, 3.0};
  const DecoupledTerminalSmc<PiecewiseDoublePowerLaw, ZdotMode::exact> ctrl{sp, PiecewiseDoublePowerLaw{}};
  const std::array<double, 4> x{-1.0471975511965976, 0.0, 0.0, 0.0};
  const auto terms = plant.terms(x);
  const ControlOutput out = ctrl.compute(x, terms, 0.0);
  CHECK(out.singular);
  CHECK(out.u == 0.0);
  // Closer to upright, with a thinner gain p/phi_s, the same loop is well posed.
  const DecoupledTerminalSmc<PiecewiseDoublePowerLaw, ZdotMode::exact> mild{{5.0, 0.8, 1.05, 1.05, 0.3, 10.0}, {}};
  CHECK_FALSE(mild.compute(x, terms, 0.0).singular);
}

TEST_CASE("u_max clips the control", "[controller]") {
  const CartPendulum plant;
  DecoupledTerminalSmc<PiecewiseDoublePowerLaw, ZdotMode::neglect> ctrl{SurfaceParams{}, {}, 5.0};
  const std::array<double, 4> x{-1.0, 0.0, 0.0, 0.0};
  CHECK(std::abs(ctrl.compute(x, plant.terms(x), 0.0).u) == 5.0);
}
