#pragma once
// The paper's fixed-time analysis of the PDPRL (Section 2.1.2, (14)-(22)), term by term,
// with k3, k4 taking their values on each piece (k3 = eps1, k4 = eps2 on 1/e <= s < 1;
// k3 = 0, k4 = eps1 + eps2 on s < 1/e). Times in seconds, s0 > 0 (use |s0|: R is odd).
//
//  (15) T1(s0)  = ln((k + k2)/(k s0^(1-alpha2) + k2)) / (k (alpha2 - 1))   for s0 >= 1
//       the exact reaching time s0 -> 1 of (14) s' = -k2 s^alpha2 - k s (the k1 term
//       dropped, so T1 bounds the true outer time from above); (21): T1 < 1/(k2(alpha2-1)).
//  (17) T2(s)   = [atan(sqrt(eps1/eps2) s^(1-beta2)) - atan(sqrt(eps1/eps2) e^(beta2-1))]
//                 / (sqrt(eps1 eps2)(1 - beta2))                          for 1/e <= s <= 1
//       the exact time s -> 1/e of (16) (needs beta1 = 2 - beta2). The printed numerator
//       s^(1-beta2)(1 - e^(beta2-1)) equals the arctan difference only at s = 1, the
//       value (22) uses; here the difference itself is evaluated. T2 < pi/(2 sqrt(eps1 eps2)(1-beta2)).
//  (19) T3(s)   = s^(1-beta2) / ((eps1 + eps2)(1 - beta2))                for s <= 1/e
//       the exact time s -> 0 of (18); printed as (1/k4)(1 - beta2). T3 < 1/((eps1+eps2)(1-beta2)).
//
//  (22) as printed, read literally (misplaced parentheses), |s0| >= 1:
//       (1 - beta2)/(eps1+eps2) + (alpha2 - 1)/k2 + (pi/2) sqrt(eps1 eps2)(1 - beta2)
//       and for |s0| < 1:  2 (1 - beta2)/(eps1+eps2) + (pi/2) sqrt(eps1 eps2)(1 - beta2).
//  (22) corrected (docs/corrections.md), valid for every s0:
//       1/(k2(alpha2-1)) + pi/(2 sqrt(eps1 eps2)(1-beta2)) + 1/((eps1+eps2)(1-beta2)).
//  piecewise-exact bound: the s0 -> inf limit of (15) plus T2(1) plus T3(1/e), a tighter
//       bound assembled from the same pieces (still >= T(s0) for every s0).
//
// Closed-form supremum (not in the paper). With alpha1 = 2 - alpha2 the outer stage is
// exact too: u = s^(alpha2-1) turns ds/(k1 s^alpha1 + k2 s^alpha2 + k s) into
// du/((alpha2-1)(k2 u^2 + k u + k1)), so
//   T_outer = Q / (alpha2 - 1),  Q = int_1^inf du/(k2 u^2 + k u + k1)
//     = 2/sqrt(-D) (pi/2 - atan((2 k2 + k)/sqrt(-D)))          D = k^2 - 4 k1 k2 < 0
//     = ln((2 k2 + k + sqrt(D))/(2 k2 + k - sqrt(D))) / sqrt(D)  D > 0
//     = 2/(2 k2 + k)                                           D = 0
// and T_inf = T_outer + T2(1) + T3(1/e) exactly (matches the quadrature to ~1e-15).
//
// Failure behaviour: throws std::invalid_argument ("key: expected ..., got ...") when a
// gain is non-positive, an exponent is outside its range, or beta1 != 2 - beta2 (the
// pieces (16)-(17) assume it; relative tolerance 1e-9). Never returns NaN.
#include <optional>

#include "control/piecewise_double_power_law.hpp"

namespace smctune {

/// Throws std::invalid_argument unless the law satisfies what (14)-(22) assume.
void require_fixed_time_pdprl(const PiecewiseDoublePowerLaw& law);

double bound_term_15(const PiecewiseDoublePowerLaw& law, double s0);  // 0 for s0 < 1
double bound_term_17(const PiecewiseDoublePowerLaw& law, double s0);  // from min(s0,1) to 1/e
double bound_term_19(const PiecewiseDoublePowerLaw& law, double s0);  // from min(s0,1/e) to 0

/// (15) + (17) + (19) at s0: exact for s0 <= 1, an upper bound of T(s0) beyond (the k1
/// term dropped in (14)); tends to piecewise_exact as s0 -> inf.
double staged_bound(const PiecewiseDoublePowerLaw& law, double s0);

/// Exact time from s0 = inf to 1, Q/(alpha2 - 1) above; nullopt unless alpha1 + alpha2 = 2
/// (relative tolerance 1e-9).
std::optional<double> outer_stage_time(const PiecewiseDoublePowerLaw& law);

/// Exact sup_s0 T(s0) = outer_stage_time + T2(1) + T3(1/e); nullopt unless the full
/// fixed-time condition holds. Throws like fixed_time_bound on inadmissible gains.
std::optional<double> closed_form_supremum(const PiecewiseDoublePowerLaw& law);

/// Every bound of Section 2.1.2 for one gain set (and s0 where it matters).
struct FixedTimeBound {
  double t1_limit = 0.0;         // lim s0->inf (15) = ln(1 + k/k2)/(k(alpha2-1))
  double t1_bound = 0.0;         // 1/(k2(alpha2-1)), (21)
  double t2_exact = 0.0;         // (17) at s = 1
  double t2_bound = 0.0;         // pi/(2 sqrt(eps1 eps2)(1-beta2))
  double t3_exact = 0.0;         // (19) at s = 1/e
  double t3_bound = 0.0;         // 1/((eps1+eps2)(1-beta2))
  double printed_22 = 0.0;       // (22) as printed, |s0| >= 1 branch
  double printed_22_inner = 0.0; // (22) as printed, |s0| < 1 branch
  double corrected_22 = 0.0;     // t1_bound + t2_bound + t3_bound
  double piecewise_exact = 0.0;  // t1_limit + t2_exact + t3_exact
  std::optional<double> t1_exact;       // outer_stage_time (alpha1 + alpha2 = 2 only)
  std::optional<double> supremum;       // closed_form_supremum
};

FixedTimeBound fixed_time_bound(const PiecewiseDoublePowerLaw& law);

}  // namespace smctune
