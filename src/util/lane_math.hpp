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
// overloads are xsimd's own (xsimd::select, xsimd::any, xsimd::all, xsimd::sqrt ...), found
// by argument-dependent lookup when the templates are instantiated with a batch, so no
// header above this one includes xsimd. Generic code calls the elementary maths
// unqualified after `using std::abs;` etc. The transcendental functions go through
// sin_of, sin_cos and PowersOf below: std::sin, std::cos, std::pow for a double, and for
// a batch VectorMath<T> (util/vector_math.hpp: glibc's libmvec). Every helper keeps the
// scalar semantics exactly, NaN included: select_max(a, b) is std::max (b only if a < b),
// clamp_like_std is std::clamp.
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <utility>

namespace smctune {

/// sin, cos, exp and log of a batch lane type T (static members), defined for xsimd
/// batches by util/vector_math.hpp, which only the batch kernels include. A class
/// template, so its specialisation is found where a kernel instantiates the loop.
template <class T>
struct VectorMath;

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

/// -v with the sign bit flipped, as the scalar unary minus does, for a batch too (xsimd
/// 8.1's AVX-512 unary minus is 0 - v, which differs at v = +-0 and for NaN): a gain
/// negated as a lane gives the bits of the double negated at every width.
template <class T>
inline T negated(const T& v) {
  if constexpr (is_scalar_lane<T>) return -v;
  else return v ^ T(-0.0);
}

/// sign(v) in {-1, 0, 1}; 0 for v = 0 and for NaN.
template <class T>
inline T sign_of(const T& v) {
  return select(v > T(0.0), T(1.0), select(v < T(0.0), T(-1.0), T(0.0)));
}

/// sin x. A double: std::sin (the scalar path's bits). A batch: VectorMath<T>::sin.
template <class T>
inline T sin_of(const T& x) {
  if constexpr (is_scalar_lane<T>) {
    using std::sin;
    return sin(x);
  } else {
    return VectorMath<T>::sin(x);
  }
}

/// {sin x, cos x}, computed once per state and shared by the plant's and the controller's
/// model terms (sim/closed_loop.hpp). A double: std::sin and std::cos (the scalar path's
/// bits). A batch: VectorMath<T>::sin and ::cos.
template <class T>
inline std::pair<T, T> sin_cos(const T& x) {
  if constexpr (is_scalar_lane<T>) {
    using std::cos;
    using std::sin;
    return {sin(x), cos(x)};
  } else {
    return {VectorMath<T>::sin(x), VectorMath<T>::cos(x)};
  }
}

/// Powers a^e of one base a >= 0 (a = 0 gives 0 for e > 0; NaN stays NaN). A double (or
/// another scalar type, e.g. ceres::Jet in the reaching-time fit): pow(a, e), the scalar
/// path's bits. A batch: exp(e log a) (VectorMath<T>) with log a computed once
/// for every exponent (the reaching laws raise one |s| to up to four powers): within a
/// few ulp of pow for the magnitudes a loop sees (relative error about
/// (|e log a| + 2) * 2^-52; docs/batch-backend.md "Agreement").
template <class T>
class PowersOf {
 public:
  explicit PowersOf(const T& a) : a_(a) {
    if constexpr (!is_scalar_lane<T>) log_a_ = VectorMath<T>::log(a);
  }
  /// a^e for an exponent shared by every lane (a double) or, for a batch, one exponent
  /// per lane (a T: the per-lane gains of sim/controller_dispatch.hpp); a lane's bits do
  /// not depend on which: exp(e_lane log a_lane) either way.
  template <class E>
  T operator()(const E& e) const {
    if constexpr (is_scalar_lane<T>) {
      using std::pow;  // double, or an automatic-differentiation scalar (ceres::pow by lookup)
      return pow(a_, T(e));
    } else {
      return VectorMath<T>::exp(T(e) * log_a_);
    }
  }

 private:
  T a_;
  T log_a_{};
};

/// Lanes of T: 1 for a double, T::size for a batch.
template <class T>
constexpr std::size_t lane_count() {
  if constexpr (is_scalar_lane<T>) return 1;
  else return T::size;
}

/// T from lane_count<T>() doubles (lane i = v[i]).
template <class T>
inline T from_lanes(const double* v) {
  if constexpr (is_scalar_lane<T>) return v[0];
  else return T::load_unaligned(v);
}

/// dst = value where mask holds (a finished lane keeps its last value).
template <class T, class M>
inline void assign_where(const M& mask, T& dst, const T& value) {
  dst = select(mask, value, dst);
}

}  // namespace smctune
