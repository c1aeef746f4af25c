#pragma once
// 2-D overhead (gantry) crane: a trolley of mass m2 driven by a horizontal force F,
// carrying a point payload m1 on a massless rope of fixed length L. One of the
// systems the paper names for form (1)-(4). Lagrange's equations (e.g. Y. Fang et
// al., "Nonlinear coupling control laws for an underactuated overhead crane system",
// IEEE/ASME Trans. Mechatronics 8(3), 2003; N. Sun, Y. Fang, "New energy analytical
// results for the regulation of underactuated overhead cranes", IEEE TIE 59(12), 2012):
//
//   (m1 + m2) X'' + m1 L (th'' cos th - th'^2 sin th) = F
//   cos th X'' + L th'' + g sin th = 0
//
// solved for the accelerations, with x1 = th (swing angle from the downward vertical,
// rad), x2 = th', x3 = X (trolley position, m), x4 = X', u = F (N):
//
//   den = m2 + m1 sin^2 x1
//   f1  = -[(m1 + m2) g sin x1 + m1 L x2^2 sin x1 cos x1] / (L den)
//   b1  = -cos x1 / (L den)
//   f2  =  m1 sin x1 (g cos x1 + L x2^2) / den
//   b2  =  1 / den
//
// b1 != 0 for |x1| < pi/2. Energy E = 1/2 (m1+m2) x4^2 + m1 L cos x1 x2 x4
// + 1/2 m1 L^2 x2^2 + m1 g L (1 - cos x1) is conserved when u = 0, d = 0.
#include <cmath>
#include <string_view>

#include "model/plant_description.hpp"

namespace smctune {

// The parameter scalar S: double, or an xsimd batch with per-lane parameters (as the
// cart-pendulum's).
template <class S>
struct BasicOverheadCraneParams {
  S g = S(9.8);   // gravity (m/s^2)
  S L = S(1.0);   // rope length (m)
  S m1 = S(1.0);  // payload mass (kg)
  S m2 = S(5.0);  // trolley mass (kg)
  bool operator==(const BasicOverheadCraneParams&) const = default;
};
using OverheadCraneParams = BasicOverheadCraneParams<double>;

template <class S>
class BasicOverheadCrane {
 public:
  using Params = BasicOverheadCraneParams<S>;
  template <class S2>
  using with_scalar = BasicOverheadCrane<S2>;

  static constexpr std::array<PlantParameter, 4> parameters{{
      {"g", "m/s^2", 9.8, "gravity"},
      {"L", "m", 1.0, "rope length"},
      {"m1", "kg", 1.0, "payload mass"},
      {"m2", "kg", 5.0, "trolley mass"},
  }};
  static constexpr std::array<PlantCoordinate, 2> coordinates{{{"payload", "rad"}, {"trolley", "m"}}};
  static constexpr PlantCoordinate input{"force", "N"};
  /// terms_at in C for `smctune export` (docs/export.md), operation for operation.
  static constexpr std::string_view c_terms = R"(  const real x2sq = x2 * x2;
  const real inv_den = R(1.0) / (P_m2 + P_m1 * s * s);
  const real inv_Lden = inv_den / P_L;
  t->f1 = -((P_m1 + P_m2) * P_g * s + P_m1 * P_L * x2sq * s * c) * inv_Lden;
  t->b1 = -c * inv_Lden;
  t->f2 = P_m1 * s * (P_g * c + P_L * x2sq) * inv_den;
  t->b2 = inv_den;
)";

  /// Parameters in the order of `parameters` (g, L, m1, m2).
  explicit BasicOverheadCrane(const std::array<S, 4>& v) : p_{v[0], v[1], v[2], v[3]} {}
  /// Every positive value is a valid crane (den = m2 + m1 sin^2 x1 > 0).
  static Validation Validate(const std::array<double, 4>&) { return std::nullopt; }

  explicit BasicOverheadCrane(const Params& params = {}) : p_(params) {}
  const Params& params() const { return p_; }

  template <class T>
  AffineTerms<T> terms(const PlantState<T>& x) const {
    using std::cos;
    using std::sin;
    return terms_at(x, T(sin(x[0])), T(cos(x[0])));
  }

  /// terms(x) given s = sin x1 and c = cos x1 (computed once for the plant and the
  /// controller's model, sim/closed_loop.hpp).
  template <class T>
  AffineTerms<T> terms_at(const PlantState<T>& x, const T& s, const T& c) const {
    const T x2sq = x[1] * x[1];
    const T inv_den = 1.0 / (p_.m2 + p_.m1 * s * s);
    const T inv_Lden = inv_den / p_.L;
    return {-((p_.m1 + p_.m2) * p_.g * s + p_.m1 * p_.L * x2sq * s * c) * inv_Lden,
            -c * inv_Lden,
            p_.m1 * s * (p_.g * c + p_.L * x2sq) * inv_den,
            inv_den};
  }

  /// Mechanical energy (J), zero at rest with the payload hanging straight down.
  double energy(const PlantState<double>& x) const {
    const double c = std::cos(x[0]);
    return 0.5 * (p_.m1 + p_.m2) * x[3] * x[3] + p_.m1 * p_.L * c * x[1] * x[3] +
           0.5 * p_.m1 * p_.L * p_.L * x[1] * x[1] + p_.m1 * p_.g * p_.L * (1.0 - c);
  }

 private:
  Params p_;
};

using OverheadCrane = BasicOverheadCrane<double>;

}  // namespace smctune
