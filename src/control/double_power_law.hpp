#pragma once
// Double power reaching law (DPRL), equation (36):
//   R(s) = k1 |s|^r sign s + k2 |s|^r1 sign s,   k1, k2 > 0, r > 1, 0 < r1 < 1.
// Fixed-time: T(s0) <= 1/(k1 (r-1)) + 1/(k2 (1-r1)) for every s0.
#include <span>

#include "control/reaching_law.hpp"

namespace smctune {

/// G: the gains' type, double (shared by every lane), or a batch (one candidate's gains
/// per lane, sim/controller_dispatch.hpp with_lane_controller; T is then that batch).
template <class G = double>
struct BasicDoublePowerLaw {
  static constexpr LawKind kind = LawKind::dprl;
  G k1 = 2.0;  // gain of the far-field power
  G k2 = 6.0;  // gain of the near-field power
  G r = 2.0;   // far-field power, r > 1
  G r1 = 0.4;  // near-field power, 0 < r1 < 1

  // k1 |s|^r sgn s + k2 |s|^r1 sgn s: the sign applied once to the sum (the same bits;
  // a batch computes log |s| once for both powers).
  template <class T>
  T rate(const T& s) const {
    using std::abs;
    const PowersOf<T> pow(abs(s));
    return with_sign_of(s, T(k1 * pow(r) + k2 * pow(r1)));
  }
  G small_s_exponent() const { return r1; }
  G large_s_exponent() const { return r; }
  std::span<const double> breakpoints() const { return {}; }
};
using DoublePowerLaw = BasicDoublePowerLaw<double>;

}  // namespace smctune
