#pragma once
// A plant written as a user of smctune writes one: a reaction-wheel (inertia-wheel)
// pendulum. A pendulum pivots freely; a motor at its end spins a wheel, and the
// reaction torque balances the pendulum upright. Lagrange's equations, with q1 the
// pendulum angle from upright, phi the wheel angle relative to the pendulum and tau the
// motor torque:
//
//   (J1 + J2) q1'' + J2 phi'' = m g l sin q1,      J2 (q1'' + phi'') = tau
//
// so J1 q1'' = m g l sin q1 - tau and phi'' = tau / J2 - q1''. In smctune's form (1)-(4)
// with x1 = q1, x3 = -phi, u = -tau (as the built-in plants: the actuated coordinate and
// the input reversed, so that b1, b2 > 0):
//
//   f1 = m g l sin x1 / J1,  b1 = 1 / J1,  f2 = m g l sin x1 / J1,  b2 = 1 / J1 + 1 / J2.
//
// J1: the pendulum's inertia about the pivot with the wheel's mass (not its spin)
// included; J2: the wheel's inertia about its axis; m l: mass times the pivot-to-centre
// distance of pendulum and wheel together.
#include <array>
#include <cmath>

#include "model/plant_description.hpp"

namespace user {

template <class S>  // S: double, or smctune's SIMD lane type (per-scenario parameters)
struct ReactionWheelPendulum {
  static constexpr std::array<smctune::PlantParameter, 5> parameters{{
      {"g", "m/s^2", 9.8, "gravity"},
      {"m", "kg", 0.3, "mass of pendulum and wheel"},
      {"l", "m", 0.1, "pivot to their centre of mass"},
      {"J1", "kg m^2", 0.004, "pendulum about the pivot, the wheel's mass included"},
      {"J2", "kg m^2", 5e-4, "wheel about its axis"},
  }};
  static constexpr std::array<smctune::PlantCoordinate, 2> coordinates{{{"pendulum", "rad"}, {"wheel", "rad"}}};
  static constexpr smctune::PlantCoordinate input{"torque", "N m"};

  explicit ReactionWheelPendulum(const std::array<S, 5>& v) : mgl_over_J1(v[1] * v[0] * v[2] / v[3]), J1(v[3]), J2(v[4]) {}

  // Every positive value is a valid plant: no further rule.
  static smctune::Validation Validate(const std::array<double, 5>&) { return std::nullopt; }

  template <class T>
  smctune::AffineTerms<T> terms(const smctune::PlantState<T>& x) const {
    using std::sin;
    const T f = mgl_over_J1 * sin(x[0]);
    return {f, T(1.0 / J1), f, T(1.0 / J1 + 1.0 / J2)};
  }

  S mgl_over_J1, J1, J2;
};

}  // namespace user
