#pragma once
// Lane maths: what lets the closed loop be written once for a plain `double` and for an
// xsimd batch of doubles (one scenario per lane, docs/batch-backend.md). Generic code
// writes value branches as masks and selects, so the same lines read like scalar code:
//
//   select(m, a, b)   a where m holds, else b   (double: m ? a : b; batch: lane-wise blend)
//   any(m), all(m)    some / every lane holds   (double: m itself)
//   && || !           lane-wise logic on masks (bool and batch_bool alike)
//   MaskOf<T>         bool for double, xsimd::batch_bool<double, A> for a batch
//
// The double overloads live here (namespace smctune, found by ordinary lookup); the batch
// overloads are xsimd's own (xsimd::select, xsimd::any, xsimd::all, xsimd::sin ...), found
// by argument-dependent lookup when the templates are instantiated with a batch, so no
// header above this one includes xsimd. Generic code calls the maths unqualified after
// `using std::sin;` etc. Every helper keeps the scalar semantics exactly, NaN included:
// select_max(a, b) is std::max (b only if a < b), clamp_like_std is std::clamp.
#include <type_traits>
#include <utility>

namespace smctune {

template <class T>
using MaskOf = decltype(std::declval<const T&>() < std::declval<const T&>());

template <class T>
inline constexpr bool is_scalar_lane = std::is_same_v<MaskOf<T>, bool>;

template <class T>
inline T select(bool mask, const T& if_true, const T& if_false) {
  return mask ? if_true : if_false;
}
inline bool any(bool mask) { return mask; }
inline bool all(bool mask) { return mask; }

/// std::max(a, b): b where a < b, else a (a NaN a stays NaN).
template <class T>
inline T select_max(const T& a, const T& b) {
  return select(a < b, b, a);
}

/// std::clamp(v, lo, hi): lo where v < lo, hi where hi < v, else v (NaN stays NaN).
template <class T>
inline T clamp_like_std(const T& v, double lo, double hi) {
  return select(v < T(lo), T(lo), select(T(hi) < v, T(hi), v));
}

/// sign(v) in {-1, 0, 1}; 0 for v = 0 and for NaN.
template <class T>
inline T sign_of(const T& v) {
  return select(v > T(0.0), T(1.0), select(v < T(0.0), T(-1.0), T(0.0)));
}

/// dst = value where mask holds (a finished lane keeps its last value).
template <class T, class M>
inline void assign_where(const M& mask, T& dst, const T& value) {
  dst = select(mask, value, dst);
}

}  // namespace smctune
