#pragma once
// The reaching-law gains of a study under their docs/parameters.md names, and the dispatch
// from a runtime LawKind to the static law types (FastPowerLaw (35), DoublePowerLaw
// (36), PiecewiseDoublePowerLaw (13)/(37)). FPRL and DPRL reuse k, k1, k2 as the paper
// does; eps1, eps2, alpha*, beta* belong to the PDPRL only; r, r1 to FPRL/DPRL.
#include <utility>

#include "util/rule_violation.hpp"

#include "control/double_power_law.hpp"
#include "control/fast_power_law.hpp"
#include "control/piecewise_double_power_law.hpp"

namespace smctune {

/// G: the gains' type, double, or a batch (one candidate's gains per lane,
/// sim/controller_dispatch.hpp with_lane_controller).
template <class G = double>
struct BasicReachingGains {
  G k = 2.0;       // FPRL, PDPRL linear gain
  G k1 = 2.0;      // DPRL |s|^r gain; PDPRL |s|^alpha1 gain
  G k2 = 6.0;      // FPRL/DPRL |s|^r1 gain; PDPRL |s|^alpha2 gain
  G eps1 = 5.0;    // PDPRL k3 on 1/e <= |s| < 1
  G eps2 = 5.0;    // PDPRL k4 on 1/e <= |s| < 1
  G alpha1 = 0.3;  // PDPRL, (0, 1)
  G alpha2 = 1.7;  // PDPRL, > 1
  G beta1 = 1.6;   // PDPRL, > 1
  G beta2 = 0.4;   // PDPRL, (0, 1)
  G r = 2.0;       // DPRL far-field power, > 1
  G r1 = 0.4;      // FPRL/DPRL near-field power, (0, 1)

  /// The first broken rule of docs/parameters.md: k, k1, k2, eps1, eps2 > 0;
  /// 0 < alpha1 < 1 < alpha2; beta1 > 1; 0 < beta2 < 1; r > 1; 0 < r1 < 1. Continuity
  /// (k + k1 + k2 = eps1 + eps2, the PDPRL's) is the study's rule: it depends on the laws
  /// run. G = double (reaching_gains.cpp).
  Validation Validate() const;
};
using ReachingGains = BasicReachingGains<double>;
template <>
Validation ReachingGains::Validate() const;

template <class G>
BasicFastPowerLaw<G> make_fast_power_law(const BasicReachingGains<G>& g) {
  return {g.k, g.k2, g.r1};
}
template <class G>
BasicDoublePowerLaw<G> make_double_power_law(const BasicReachingGains<G>& g) {
  return {g.k1, g.k2, g.r, g.r1};
}
template <class G>
BasicPiecewiseDoublePowerLaw<G> make_piecewise_double_power_law(const BasicReachingGains<G>& g) {
  return {g.k, g.k1, g.k2, g.eps1, g.eps2, g.alpha1, g.alpha2, g.beta1, g.beta2};
}

/// Calls f(law) with the static law type selected by `kind` (gains of type G); returns f's result.
template <class G, class F>
decltype(auto) with_reaching_law(LawKind kind, const BasicReachingGains<G>& gains, F&& f) {
  switch (kind) {
    case LawKind::fprl: return std::forward<F>(f)(make_fast_power_law(gains));
    case LawKind::dprl: return std::forward<F>(f)(make_double_power_law(gains));
    case LawKind::pdprl: break;
  }
  return std::forward<F>(f)(make_piecewise_double_power_law(gains));
}

}  // namespace smctune
