#pragma once
// VectorMath<xsimd::batch<double, A>> (declared in util/lane_math.hpp): the sin, cos, exp
// and log of the batch backend, W lanes per call. Included only by the batch kernels
// (sim/batch_kernel.hpp), each compiled for its own instruction set.
//
// On x86-64 with glibc they are glibc's libmvec, the vector variants of libm that the
// x86-64 vector function ABI names _ZGV<isa>N<W>v_<name>:
//
//   width 8, AVX-512  _ZGVeN8v_sin ...    width 4, AVX2  _ZGVdN4v_sin ...
//   width 2, SSE2     _ZGVbN2v_sin ...
//
// (glibc's own headers declare them only under -ffast-math, which this project never
// uses, so they are declared here). glibc documents them to within 4 ulp of the correctly
// rounded result (docs/batch-backend.md "Agreement"); special values as libm: log(0) =
// -inf, exp(-inf) = 0, NaN in gives NaN out, so the loop's non-finite checks see them.
// Measured on the development machine, per element at 8 lanes: sin 0.48 ns (xsimd 8.1:
// 0.97-1.12 ns), log 0.68 ns (0.85), exp 0.57 ns (0.54); scalar libm sin + cos 10.9 ns.
// Without libmvec (CMake defines SMCTUNE_WITH_LIBMVEC when it finds it; another
// architecture or C library) xsimd's own functions.
#include <xsimd/xsimd.hpp>

#include "util/lane_math.hpp"

#if defined(SMCTUNE_WITH_LIBMVEC) && defined(__x86_64__)
#define SMCTUNE_HAVE_LIBMVEC 1
#include <immintrin.h>

// Declares libmvec's sin, cos, exp, log for register type REG under the ABI prefix PREFIX
// and wraps them as smctune::vector_math_detail::sin(REG) etc.: one overload per register
// type, so a batch's register type picks its ISA's variant. Static (internal linkage):
// each kernel, compiled with its own -m flags, keeps its own copies, so the linker can
// never hand the SSE2 kernel a wrapper compiled with AVX-512 encodings.
#define SMCTUNE_LIBMVEC_FUNCTION(REG, PREFIX, NAME)                  \
  extern "C" REG PREFIX##NAME(REG);                                  \
  namespace smctune::vector_math_detail {                            \
  static inline REG NAME(REG x) { return PREFIX##NAME(x); }          \
  }
#define SMCTUNE_LIBMVEC_WIDTH(REG, PREFIX)        \
  SMCTUNE_LIBMVEC_FUNCTION(REG, PREFIX, sin)      \
  SMCTUNE_LIBMVEC_FUNCTION(REG, PREFIX, cos)      \
  SMCTUNE_LIBMVEC_FUNCTION(REG, PREFIX, exp)      \
  SMCTUNE_LIBMVEC_FUNCTION(REG, PREFIX, log)

SMCTUNE_LIBMVEC_WIDTH(__m128d, _ZGVbN2v_)  // SSE2, 2 lanes: every x86-64
#if defined(__AVX2__)
SMCTUNE_LIBMVEC_WIDTH(__m256d, _ZGVdN4v_)  // AVX2, 4 lanes
#endif
#if defined(__AVX512F__)
SMCTUNE_LIBMVEC_WIDTH(__m512d, _ZGVeN8v_)  // AVX-512, 8 lanes
#endif
#undef SMCTUNE_LIBMVEC_WIDTH
#undef SMCTUNE_LIBMVEC_FUNCTION
#endif

namespace smctune {

template <class A>
struct VectorMath<xsimd::batch<double, A>> {
  using T = xsimd::batch<double, A>;
#if defined(SMCTUNE_HAVE_LIBMVEC)
  using Register = typename T::register_type;
  static T sin(const T& x) { return vector_math_detail::sin(static_cast<Register>(x)); }
  static T cos(const T& x) { return vector_math_detail::cos(static_cast<Register>(x)); }
  static T exp(const T& x) { return vector_math_detail::exp(static_cast<Register>(x)); }
  static T log(const T& x) { return vector_math_detail::log(static_cast<Register>(x)); }
#else
  static T sin(const T& x) { return xsimd::sin(x); }
  static T cos(const T& x) { return xsimd::cos(x); }
  static T exp(const T& x) { return xsimd::exp(x); }
  static T log(const T& x) { return xsimd::log(x); }
#endif
};

}  // namespace smctune
