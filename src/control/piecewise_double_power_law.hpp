#pragma once
// Piecewise double power reaching law (PDPRL), equations (13) and (37):
//
//   |s| >= 1        R = k1 |s|^alpha1 sgn s + k2 |s|^alpha2 sgn s + k s
//   1/e <= |s| < 1  R = eps1 |s|^beta1 sgn s + eps2 |s|^beta2 sgn s      (k3 = eps1, k4 = eps2)
//   |s| < 1/e       R = (eps1 + eps2) |s|^beta2 sgn s                    (k3 = 0, k4 = eps1+eps2)
//
// Continuity at |s| = 1 is the paper's constraint k + k1 + k2 = k3 + k4 = eps1 + eps2
// (continuity_residual() below). R is NOT continuous at |s| = 1/e: there it jumps by
//   jump_at_inv_e() = eps1 e^-beta1 + eps2 e^-beta2 - (eps1 + eps2) e^-beta2
// (outer minus inner limit), negative whenever beta1 > beta2; reported, not hidden.
// Fixed-time condition of Section 2.1.2: alpha1 + alpha2 = 2, beta1 + beta2 = 2.
#include <array>
#include <cmath>
#include <numbers>
#include <span>

#include "control/reaching_law.hpp"

namespace smctune {

/// G: the gains' type, double (shared by every lane), or a batch (one candidate's gains
/// per lane, sim/controller_dispatch.hpp with_lane_controller; T is then that batch).
template <class G = double>
struct BasicPiecewiseDoublePowerLaw {
  static constexpr LawKind kind = LawKind::pdprl;
  static constexpr double inv_e = 1.0 / std::numbers::e;
  static constexpr std::array<double, 2> switch_points = {inv_e, 1.0};

  G k = 2.0;        // linear gain, |s| >= 1
  G k1 = 2.0;       // gain of |s|^alpha1, |s| >= 1
  G k2 = 6.0;       // gain of |s|^alpha2, |s| >= 1
  G eps1 = 5.0;     // k3 on 1/e <= |s| < 1
  G eps2 = 5.0;     // k4 on 1/e <= |s| < 1
  G alpha1 = 0.3;   // 0 < alpha1 < 1
  G alpha2 = 1.7;   // alpha2 > 1
  G beta1 = 1.6;    // beta1 > 1
  G beta2 = 0.4;    // 0 < beta2 < 1

  // One copy for double and batches: a piece is computed only when some lane lies in
  // it (for a double, exactly the scalar branch), and selected lane by lane.
  template <class T>
  T rate(const T& s) const {
    using std::abs;
    const T a = abs(s);
    const PowersOf<T> pow(a);  // a^e for the four exponents (one log a in a batch)
    const auto outer = a >= T(1.0);
    const auto middle = !outer && a >= T(inv_e);
    const auto inner = !outer && !middle && a > T(0.0);
    T magnitude(0.0);
    if (any(outer)) magnitude = select(outer, T(k1 * pow(alpha1) + k2 * pow(alpha2) + k * a), magnitude);
    if (any(middle)) magnitude = select(middle, T(eps1 * pow(beta1) + eps2 * pow(beta2)), magnitude);
    if (any(inner)) magnitude = select(inner, T((eps1 + eps2) * pow(beta2)), magnitude);
    return select(s > T(0.0), magnitude, select(s < T(0.0), T(-magnitude), T(0.0)));
  }
  G small_s_exponent() const { return beta2; }
  G large_s_exponent() const { return alpha2; }
  std::span<const double> breakpoints() const { return switch_points; }

  /// k + k1 + k2 - (eps1 + eps2): zero iff R is continuous at |s| = 1.
  G continuity_residual() const { return k + k1 + k2 - (eps1 + eps2); }
  /// R(1/e+) - R(1/e-), the jump where k3, k4 switch (G = double).
  double jump_at_inv_e() const {
    return eps1 * std::exp(-beta1) + eps2 * std::exp(-beta2) - (eps1 + eps2) * std::exp(-beta2);
  }
};
using PiecewiseDoublePowerLaw = BasicPiecewiseDoublePowerLaw<double>;

}  // namespace smctune
