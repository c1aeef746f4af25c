#pragma once
// Reaching laws s' = -R(s) of the paper. R is odd, R(0) = 0 and s R(s) > 0 for s != 0,
// so V = s^2/2 decreases (30)-(32). Concept table (valid expressions, L a law):
//
//   law.rate(s)            -> T       R(s) for T = double or an xsimd batch (one s per
//                                     lane; util/lane_math.hpp)
//   law.small_s_exponent() -> double  beta with R(s) ~ C |s|^beta as s -> 0
//                                     (beta < 1: finite-time reaching)
//   law.large_s_exponent() -> double  the largest power of |s| in R as s -> inf
//                                     (> 1: fixed time, sup_s0 T(s0) finite)
//   law.breakpoints()      -> array   |s| where R switches pieces (may be empty)
//   L::kind                -> LawKind
#include <array>
#include <cmath>
#include <concepts>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "util/lane_math.hpp"

namespace smctune {

enum class LawKind { fprl, dprl, pdprl };

/// The law's name in study files, --law and outputs: "fprl", "dprl", "pdprl".
std::string_view to_string(LawKind kind);
/// The law named `name` (to_string's inverse); nothing for any other text.
std::optional<LawKind> parse_law_kind(std::string_view name);
/// Every law name, in LawKind order.
std::vector<std::string> law_kind_names();
/// The admissible names as a rule reads: "one of {fprl, dprl, pdprl}".
inline constexpr std::string_view law_kind_rule = "one of {fprl, dprl, pdprl}";

/// magnitude sign(s): magnitude for s > 0, -magnitude for s < 0, 0 at s = 0 and for a
/// NaN s (for a product k m it is exactly k (m sign s), so laws may sum magnitudes first).
template <class T>
T with_sign_of(const T& s, const T& magnitude) {
  return select(s > T(0.0), magnitude, select(s < T(0.0), T(-magnitude), T(0.0)));
}

/// |s|^a sign(s), the building block of every power reaching law; 0 at s = 0 (and for
/// a NaN s). The power a is a double, or for a batch per lane (a T).
template <class T, class E>
T signed_power(const T& s, const E& a) {
  using std::abs;
  return with_sign_of(s, PowersOf<T>(abs(s))(a));
}

template <class L>
concept ReachingLaw = requires(const L& law, double s) {
  { law.rate(s) } -> std::same_as<double>;
  { law.small_s_exponent() } -> std::convertible_to<double>;
  { law.large_s_exponent() } -> std::convertible_to<double>;
  { law.breakpoints() } -> std::convertible_to<std::span<const double>>;
  { L::kind } -> std::convertible_to<LawKind>;
};

/// True when T(s0) = int_0^s0 ds/R(s) stays bounded as s0 -> inf (fixed-time law).
template <ReachingLaw L>
bool has_finite_supremum(const L& law) {
  return law.small_s_exponent() < 1.0 && law.large_s_exponent() > 1.0;
}

}  // namespace smctune
