#pragma once
// Cart-inverted pendulum, equation (33) of the paper (the Slotine-Li benchmark form).
//
//   den = (4/3)(m1 + m2) - m1 cos^2 x1
//   f1  = [(m1 + m2) g sin x1 - m1 L sin x1 cos x1 x2^2] / (L den)
//   b1  = cos x1 / (L den)
//   f2  = [-(4/3) m1 L x2^2 sin x1 + m1 g sin x1 cos x1] / den
//   b2  = 4 / (3 den)
//
// x1: pendulum angle from upright (rad), x2 its rate, x3 cart position (m), x4 its
// velocity. m1 is the pendulum (a uniform rod of half-length L, inertia m1 L^2/3 about
// its centre), m2 the cart. Sign convention: (33) is the classic model with the cart
// axis reversed (x3 = -X) and u the opposite of the horizontal force F on the cart
// (u = -F). In that convention the mechanical energy is
//   E = 1/2 (m1+m2) x4^2 - m1 L cos x1 x2 x4 + 2/3 m1 L^2 x2^2 + m1 g L cos x1,
// conserved when u = 0, d = 0 (see energy()).
//
// The parameter scalar S is double for one plant, or an xsimd batch for a batch of
// scenarios whose lanes carry their own m1, L, ... (sim/batch_kernel.hpp); terms<T>
// is the same maths for both.
#include <cmath>
#include <string_view>

#include "model/plant_description.hpp"

namespace smctune {

template <class S>
struct BasicCartPendulumParams {
  S g = S(9.8);    // gravity (m/s^2)
  S L = S(0.5);    // half-length of the pendulum: pivot to centre of mass (m)
  S m1 = S(0.05);  // pendulum mass (kg)
  S m2 = S(1.0);   // cart mass (kg)
  bool operator==(const BasicCartPendulumParams&) const = default;
};
using CartPendulumParams = BasicCartPendulumParams<double>;

template <class S>
class BasicCartPendulum {
 public:
  using Params = BasicCartPendulumParams<S>;
  template <class S2>
  using with_scalar = BasicCartPendulum<S2>;

  static constexpr std::array<PlantParameter, 4> parameters{{
      {"g", "m/s^2", 9.8, "gravity"},
      {"L", "m", 0.5, "half-length of the pendulum: pivot to centre of mass"},
      {"m1", "kg", 0.05, "pendulum mass"},
      {"m2", "kg", 1.0, "cart mass"},
  }};
  static constexpr std::array<PlantCoordinate, 2> coordinates{{{"pendulum", "rad"}, {"cart", "m"}}};
  static constexpr PlantCoordinate input{"force", "N"};  // u = -F (header comment)
  /// terms_at in C for `smctune export` (docs/export.md): the same operations in the same
  /// order, so the exported controller's model gives the same bits.
  static constexpr std::string_view c_terms = R"(  const real mt = P_m1 + P_m2;
  const real four_thirds_mt = (R(4.0) / R(3.0)) * mt;
  const real mt_g = mt * P_g;
  const real m1_L = P_m1 * P_L;
  const real m1_g = P_m1 * P_g;
  const real minus_four_thirds_m1_L = -(R(4.0) / R(3.0)) * P_m1 * P_L;
  const real x2sq = x2 * x2;
  const real den = four_thirds_mt - P_m1 * c * c;
  const real inv_den = R(1.0) / den;
  const real inv_Lden = inv_den / P_L;
  t->f1 = (mt_g * s - m1_L * s * c * x2sq) * inv_Lden;
  t->b1 = c * inv_Lden;
  t->f2 = (minus_four_thirds_m1_L * x2sq * s + m1_g * s * c) * inv_den;
  t->b2 = (R(4.0) / R(3.0)) * inv_den;
)";

  /// Parameters in the order of `parameters` (g, L, m1, m2).
  explicit BasicCartPendulum(const std::array<S, 4>& v) : BasicCartPendulum(Params{v[0], v[1], v[2], v[3]}) {}
  /// Every positive value is a valid cart-pendulum (den > 0 for any m1, m2 > 0).
  static Validation Validate(const std::array<double, 4>&) { return std::nullopt; }

  explicit BasicCartPendulum(const Params& params = {})
      : p_(params),
        mt_(p_.m1 + p_.m2),
        four_thirds_mt_((4.0 / 3.0) * mt_),
        mt_g_(mt_ * p_.g),
        m1_L_(p_.m1 * p_.L),
        m1_g_(p_.m1 * p_.g),
        minus_four_thirds_m1_L_(-(4.0 / 3.0) * p_.m1 * p_.L) {}
  const Params& params() const { return p_; }

  template <class T>
  AffineTerms<T> terms(const PlantState<T>& x) const {
    using std::cos;
    using std::sin;
    return terms_at(x, T(sin(x[0])), T(cos(x[0])));
  }

  /// terms(x) given s = sin x1 and c = cos x1 (computed once for the plant and the
  /// controller's model, sim/closed_loop.hpp).
  /// The parameter products are the constructor's (the same roundings as forming them
  /// here, left to right: the bits do not depend on where they are formed).
  template <class T>
  AffineTerms<T> terms_at(const PlantState<T>& x, const T& s, const T& c) const {
    const T x2sq = x[1] * x[1];
    const T den = four_thirds_mt_ - p_.m1 * c * c;
    const T inv_den = 1.0 / den;
    const T inv_Lden = inv_den / p_.L;
    return {(mt_g_ * s - m1_L_ * s * c * x2sq) * inv_Lden,
            c * inv_Lden,
            (minus_four_thirds_m1_L_ * x2sq * s + m1_g_ * s * c) * inv_den,
            (4.0 / 3.0) * inv_den};
  }

  /// Mechanical energy (J) in the paper's sign convention (header comment).
  double energy(const PlantState<double>& x) const {
    const double c = std::cos(x[0]);
    return 0.5 * (p_.m1 + p_.m2) * x[3] * x[3] - p_.m1 * p_.L * c * x[1] * x[3] +
           (2.0 / 3.0) * p_.m1 * p_.L * p_.L * x[1] * x[1] + p_.m1 * p_.g * p_.L * c;
  }

 private:
  Params p_;
  // Products of the parameters used by terms_at: mt = m1 + m2, (4/3) mt, mt g, m1 L, m1 g,
  // -(4/3) m1 L.
  S mt_, four_thirds_mt_, mt_g_, m1_L_, m1_g_, minus_four_thirds_m1_L_;
};

using CartPendulum = BasicCartPendulum<double>;

}  // namespace smctune
