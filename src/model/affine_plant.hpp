#pragma once
// Fourth-order underactuated plants in the paper's affine form (1)-(4), with the
// lumped disturbance d of (25) entering the primary (unactuated-angle) channel:
//
//   x1' = x2,   x2' = f1(x) + b1(x) u + d,   x3' = x4,   x4' = f2(x) + b2(x) u.
//
// A plant is any const value type that returns (f1, b1, f2, b2) for a state. Models
// hold parameters only (no hidden state) and are shared read-only across threads.
#include <array>
#include <concepts>

namespace smctune {

/// State [x1, x2, x3, x4]: primary angle (rad), its rate (rad/s), secondary
/// coordinate (m or rad) and its rate.
template <class T>
using PlantState = std::array<T, 4>;

/// The four functions of form (1)-(4) evaluated at one state.
template <class T>
struct AffineTerms {
  T f1;  // drift of x2'  (rad/s^2)
  T b1;  // input gain of x2'  (rad/s^2 per unit u); nonzero where the model is valid
  T f2;  // drift of x4'
  T b2;  // input gain of x4'
};

/// The one valid expression the closed loop needs of a plant (Odeint-style concept table):
///   p.terms(x)      -> AffineTerms<double>   (f1, b1, f2, b2) at state x
/// (a plant type of the registry meets PlantType, model/plant_description.hpp).
template <class P>
concept UnderactuatedPlant = requires(const P& p, const PlantState<double>& x) {
  { p.terms(x) } -> std::same_as<AffineTerms<double>>;
};

}  // namespace smctune
