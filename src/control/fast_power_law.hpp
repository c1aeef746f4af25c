#pragma once
// Fast power reaching law (FPRL), equation (35):  R(s) = k s + k2 |s|^r1 sign s,
// with k > 0, k2 > 0, 0 < r1 < 1. Finite-time but not fixed-time: the linear term
// makes T(s0) grow like ln(s0)/k for large s0.
#include <array>
#include <span>

#include "control/reaching_law.hpp"

namespace smctune {

/// G: the gains' type, double (shared by every lane), or a batch (one candidate's gains
/// per lane, sim/controller_dispatch.hpp with_lane_controller; T is then that batch).
template <class G = double>
struct BasicFastPowerLaw {
  static constexpr LawKind kind = LawKind::fprl;
  G k = 2.0;   // linear gain (1/s)
  G k2 = 6.0;  // power gain (|s|^(1-r1)/s)
  G r1 = 0.4;  // power, 0 < r1 < 1

  template <class T>
  T rate(const T& s) const {
    return k * s + k2 * signed_power(s, r1);
  }
  G small_s_exponent() const { return r1; }
  double large_s_exponent() const { return 1.0; }
  std::span<const double> breakpoints() const { return {}; }
};
using FastPowerLaw = BasicFastPowerLaw<double>;

}  // namespace smctune
