#pragma once
// Double power reaching law (DPRL), equation (36):
//   R(s) = k1 |s|^r sign s + k2 |s|^r1 sign s,   k1, k2 > 0, r > 1, 0 < r1 < 1.
// Fixed-time: T(s0) <= 1/(k1 (r-1)) + 1/(k2 (1-r1)) for every s0.
#include <span>

#include "control/reaching_law.hpp"

namespace smctune {

struct DoublePowerLaw {
  static constexpr LawKind kind = LawKind::dprl;
  double k1 = 2.0;  // gain of the far-field power
  double k2 = 6.0;  // gain of the near-field power
  double r = 2.0;   // far-field power, r > 1
  double r1 = 0.4;  // near-field power, 0 < r1 < 1

  // k1 |s|^r sgn s + k2 |s|^r1 sgn s: the sign applied once to the sum (the same bits;
  // a batch computes log |s| once for both powers).
  template <class T>
  T rate(const T& s) const {
    using std::abs;
    const PowersOf<T> pow(abs(s));
    return with_sign_of(s, T(k1 * pow(r) + k2 * pow(r1)));
  }
  double small_s_exponent() const { return r1; }
  double large_s_exponent() const { return r; }
  std::span<const double> breakpoints() const { return {}; }
};

}  // namespace smctune
