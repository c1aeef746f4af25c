#pragma once
// LanePair<B>: two registers of the lane type B (an xsimd batch) side by side, a lane type
// of 2 B::size lanes for the loop of sim/closed_loop.hpp (docs/batch-backend.md "Two
// registers per lane type"). Lanes 0 .. B::size - 1 are `lo`, the others `hi`; every
// operation is B's operation on each half, in the same order, so a lane's bits are those
// of B's kernel at every step (the same lines, the same roundings, no fused multiply-add).
// What it buys is instruction-level parallelism: the closed loop is one long chain of
// dependent operations per sample (state -> sin, cos -> plant terms -> RK4 stage -> ...),
// so one register's chain leaves most of the core's vector units idle; two independent
// chains interleaved fill them (measured: docs/batch-backend.md).
//
// Included only by the batch kernels (sim/batch_kernel.hpp), after xsimd. The free
// functions below are found by argument-dependent lookup, as xsimd's are for B.
#include <cstddef>
#include <type_traits>

#include "util/lane_math.hpp"

namespace smctune {

/// A mask of a LanePair: B's mask type M for each half.
template <class M>
struct MaskPair {
  M lo, hi;
  MaskPair() = default;
  MaskPair(const M& l, const M& h) : lo(l), hi(h) {}
  explicit MaskPair(bool v) : lo(v), hi(v) {}
};

template <class M>
inline MaskPair<M> operator&&(const MaskPair<M>& a, const MaskPair<M>& b) { return {a.lo && b.lo, a.hi && b.hi}; }
template <class M>
inline MaskPair<M> operator||(const MaskPair<M>& a, const MaskPair<M>& b) { return {a.lo || b.lo, a.hi || b.hi}; }
template <class M>
inline MaskPair<M> operator&(const MaskPair<M>& a, const MaskPair<M>& b) { return {a.lo & b.lo, a.hi & b.hi}; }
template <class M>
inline MaskPair<M> operator|(const MaskPair<M>& a, const MaskPair<M>& b) { return {a.lo | b.lo, a.hi | b.hi}; }
template <class M>
inline MaskPair<M> operator!(const MaskPair<M>& a) { return {!a.lo, !a.hi}; }
template <class M>
inline bool any(const MaskPair<M>& m) { return any(m.lo) || any(m.hi); }
template <class M>
inline bool all(const MaskPair<M>& m) { return all(m.lo) && all(m.hi); }

template <class B>
struct LanePair {
  using half_type = B;
  using value_type = double;
  using batch_bool_type = MaskPair<typename B::batch_bool_type>;
  static constexpr std::size_t size = 2 * B::size;

  B lo, hi;

  LanePair() = default;
  LanePair(double v) : lo(v), hi(v) {}  // NOLINT: a double broadcasts to every lane, as for B
  LanePair(const B& l, const B& h) : lo(l), hi(h) {}

  static LanePair load_unaligned(const double* p) { return {B::load_unaligned(p), B::load_unaligned(p + B::size)}; }
  static LanePair load_aligned(const double* p) { return {B::load_aligned(p), B::load_aligned(p + B::size)}; }
  void store_unaligned(double* p) const {
    lo.store_unaligned(p);
    hi.store_unaligned(p + B::size);
  }
  void store_aligned(double* p) const {
    lo.store_aligned(p);
    hi.store_aligned(p + B::size);
  }

  LanePair& operator+=(const LanePair& o) { return *this = {lo + o.lo, hi + o.hi}; }
  LanePair& operator-=(const LanePair& o) { return *this = {lo - o.lo, hi - o.hi}; }
  LanePair& operator*=(const LanePair& o) { return *this = {lo * o.lo, hi * o.hi}; }
  LanePair& operator/=(const LanePair& o) { return *this = {lo / o.lo, hi / o.hi}; }
};

// Arithmetic and comparisons: B's on each half; a double operand broadcasts as for B.
#define SMCTUNE_LANE_PAIR_BINARY(OP)                                                                             \
  template <class B>                                                                                             \
  inline LanePair<B> operator OP(const LanePair<B>& a, const LanePair<B>& b) { return {a.lo OP b.lo, a.hi OP b.hi}; } \
  template <class B>                                                                                             \
  inline LanePair<B> operator OP(const LanePair<B>& a, double b) { return {a.lo OP B(b), a.hi OP B(b)}; }        \
  template <class B>                                                                                             \
  inline LanePair<B> operator OP(double a, const LanePair<B>& b) { return {B(a) OP b.lo, B(a) OP b.hi}; }
SMCTUNE_LANE_PAIR_BINARY(+)
SMCTUNE_LANE_PAIR_BINARY(-)
SMCTUNE_LANE_PAIR_BINARY(*)
SMCTUNE_LANE_PAIR_BINARY(/)
SMCTUNE_LANE_PAIR_BINARY(^)
#undef SMCTUNE_LANE_PAIR_BINARY

#define SMCTUNE_LANE_PAIR_COMPARE(OP)                                                                      \
  template <class B>                                                                                       \
  inline typename LanePair<B>::batch_bool_type operator OP(const LanePair<B>& a, const LanePair<B>& b) {   \
    return {a.lo OP b.lo, a.hi OP b.hi};                                                                   \
  }                                                                                                        \
  template <class B>                                                                                       \
  inline typename LanePair<B>::batch_bool_type operator OP(const LanePair<B>& a, double b) {               \
    return {a.lo OP B(b), a.hi OP B(b)};                                                                   \
  }                                                                                                        \
  template <class B>                                                                                       \
  inline typename LanePair<B>::batch_bool_type operator OP(double a, const LanePair<B>& b) {               \
    return {B(a) OP b.lo, B(a) OP b.hi};                                                                   \
  }
SMCTUNE_LANE_PAIR_COMPARE(<)
SMCTUNE_LANE_PAIR_COMPARE(<=)
SMCTUNE_LANE_PAIR_COMPARE(>)
SMCTUNE_LANE_PAIR_COMPARE(>=)
SMCTUNE_LANE_PAIR_COMPARE(==)
SMCTUNE_LANE_PAIR_COMPARE(!=)
#undef SMCTUNE_LANE_PAIR_COMPARE

template <class B>
inline LanePair<B> operator-(const LanePair<B>& a) { return {-a.lo, -a.hi}; }

template <class B>
inline LanePair<B> select(const MaskPair<typename B::batch_bool_type>& m, const LanePair<B>& a, const LanePair<B>& b) {
  return {select(m.lo, a.lo, b.lo), select(m.hi, a.hi, b.hi)};
}
template <class B>
inline LanePair<B> abs(const LanePair<B>& a) { return {abs(a.lo), abs(a.hi)}; }
template <class B>
inline LanePair<B> sqrt(const LanePair<B>& a) { return {sqrt(a.lo), sqrt(a.hi)}; }
template <class B>
inline LanePair<B> round(const LanePair<B>& a) { return {round(a.lo), round(a.hi)}; }
template <class B>
inline LanePair<B> copysign(const LanePair<B>& a, const LanePair<B>& b) { return {copysign(a.lo, b.lo), copysign(a.hi, b.hi)}; }
template <class B>
inline typename LanePair<B>::batch_bool_type isfinite(const LanePair<B>& a) { return {isfinite(a.lo), isfinite(a.hi)}; }

// The elementary functions a plant's terms may call unqualified (docs/user-plants.md: "the
// lane type brings its own sin"): B's function, found by argument-dependent lookup as for
// B itself (xsimd's), on each half, so a user plant's lanes have the 8-lane kernel's bits.
#define SMCTUNE_LANE_PAIR_UNARY(F)                                  \
  template <class B>                                                \
  inline LanePair<B> F(const LanePair<B>& a) {                      \
    return {F(a.lo), F(a.hi)};                                      \
  }
SMCTUNE_LANE_PAIR_UNARY(sin)
SMCTUNE_LANE_PAIR_UNARY(cos)
SMCTUNE_LANE_PAIR_UNARY(tan)
SMCTUNE_LANE_PAIR_UNARY(asin)
SMCTUNE_LANE_PAIR_UNARY(acos)
SMCTUNE_LANE_PAIR_UNARY(atan)
SMCTUNE_LANE_PAIR_UNARY(sinh)
SMCTUNE_LANE_PAIR_UNARY(cosh)
SMCTUNE_LANE_PAIR_UNARY(tanh)
SMCTUNE_LANE_PAIR_UNARY(exp)
SMCTUNE_LANE_PAIR_UNARY(expm1)
SMCTUNE_LANE_PAIR_UNARY(log)
SMCTUNE_LANE_PAIR_UNARY(log1p)
SMCTUNE_LANE_PAIR_UNARY(cbrt)
SMCTUNE_LANE_PAIR_UNARY(fabs)
SMCTUNE_LANE_PAIR_UNARY(floor)
SMCTUNE_LANE_PAIR_UNARY(ceil)
SMCTUNE_LANE_PAIR_UNARY(trunc)
SMCTUNE_LANE_PAIR_UNARY(log10)
SMCTUNE_LANE_PAIR_UNARY(log2)
SMCTUNE_LANE_PAIR_UNARY(exp2)
SMCTUNE_LANE_PAIR_UNARY(asinh)
SMCTUNE_LANE_PAIR_UNARY(acosh)
SMCTUNE_LANE_PAIR_UNARY(atanh)
SMCTUNE_LANE_PAIR_UNARY(erf)
SMCTUNE_LANE_PAIR_UNARY(erfc)
SMCTUNE_LANE_PAIR_UNARY(sign)
#undef SMCTUNE_LANE_PAIR_UNARY

#define SMCTUNE_LANE_PAIR_BINARY_FUNCTION(F)                                                       \
  template <class B>                                                                               \
  inline LanePair<B> F(const LanePair<B>& a, const LanePair<B>& b) {                               \
    return {F(a.lo, b.lo), F(a.hi, b.hi)};                                                         \
  }                                                                                                \
  template <class B>                                                                               \
  inline LanePair<B> F(const LanePair<B>& a, double b) { return {F(a.lo, B(b)), F(a.hi, B(b))}; } \
  template <class B>                                                                               \
  inline LanePair<B> F(double a, const LanePair<B>& b) { return {F(B(a), b.lo), F(B(a), b.hi)}; }
SMCTUNE_LANE_PAIR_BINARY_FUNCTION(pow)
SMCTUNE_LANE_PAIR_BINARY_FUNCTION(atan2)
SMCTUNE_LANE_PAIR_BINARY_FUNCTION(hypot)
SMCTUNE_LANE_PAIR_BINARY_FUNCTION(fmin)
SMCTUNE_LANE_PAIR_BINARY_FUNCTION(fmax)
SMCTUNE_LANE_PAIR_BINARY_FUNCTION(min)
SMCTUNE_LANE_PAIR_BINARY_FUNCTION(max)
SMCTUNE_LANE_PAIR_BINARY_FUNCTION(fmod)
SMCTUNE_LANE_PAIR_BINARY_FUNCTION(remainder)
SMCTUNE_LANE_PAIR_BINARY_FUNCTION(fdim)
#undef SMCTUNE_LANE_PAIR_BINARY_FUNCTION

/// pow with a whole exponent: B's integer power on each half (xsimd's pow(batch, int) is
/// its own routine, by repeated multiplication, with other roundings than pow(batch,
/// double)), as at width 8.
template <class B, class I>
  requires std::is_integral_v<I>
inline LanePair<B> pow(const LanePair<B>& a, I n) {
  return {pow(a.lo, n), pow(a.hi, n)};
}

/// fma and clip as B's on each half (fma rounds once, as B's fma does).
template <class B>
inline LanePair<B> fma(const LanePair<B>& a, const LanePair<B>& b, const LanePair<B>& c) {
  return {fma(a.lo, b.lo, c.lo), fma(a.hi, b.hi, c.hi)};
}
template <class B>
inline LanePair<B> clip(const LanePair<B>& x, const LanePair<B>& lo, const LanePair<B>& hi) {
  return {clip(x.lo, lo.lo, hi.lo), clip(x.hi, lo.hi, hi.hi)};
}

/// VectorMath (util/lane_math.hpp) of a pair: B's functions on each half.
template <class B>
struct VectorMath<LanePair<B>> {
  using T = LanePair<B>;
  static T sin(const T& x) { return {VectorMath<B>::sin(x.lo), VectorMath<B>::sin(x.hi)}; }
  static T cos(const T& x) { return {VectorMath<B>::cos(x.lo), VectorMath<B>::cos(x.hi)}; }
  static T exp(const T& x) { return {VectorMath<B>::exp(x.lo), VectorMath<B>::exp(x.hi)}; }
  static T log(const T& x) { return {VectorMath<B>::log(x.lo), VectorMath<B>::log(x.hi)}; }
};

}  // namespace smctune
