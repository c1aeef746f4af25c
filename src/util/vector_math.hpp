#pragma once
// VectorMath<xsimd::batch<double, A>> (declared in util/lane_math.hpp): the sin, cos, exp
// and log of the batch backend, W lanes per call. Included only by the batch kernels
// (sim/batch_kernel.hpp), each compiled for its own instruction set.
//
// On x86-64 with glibc they are glibc's libmvec, the vector variants of libm that the
// x86-64 vector function ABI names _ZGV<isa>N<W>v_<name>:
//
//   width 4, AVX2     _ZGVdN4v_sin ...    width 2, SSE2  _ZGVbN2v_sin ...
//   width 8, AVX-512  _ZGVeN8v_sin, _cos, _exp; log by _ZGVdN4v_log per half (below)
//
// (glibc's own headers declare them only under -ffast-math, which this project never
// uses, so they are declared here). glibc documents them to within 4 ulp of the correctly
// rounded result (docs/batch-backend.md "Agreement"); special values as libm: log(0) =
// -inf, exp(-inf) = 0, NaN in gives NaN out, so the loop's non-finite checks see them.
// Measured on the development machine, per element at 8 lanes: sin 0.45 ns (xsimd 8.1:
// 0.94-1.02 ns), exp 0.55 ns (0.50), log 1.06 ns as two AVX2 halves (0.62 ns for
// glibc's AVX-512 log, 0.60 for xsimd's); scalar libm sin + cos 10-11 ns
// (tests/bench/vector_math_bench.cpp).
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
#if !defined(__AVX2__)
#error "the 8-lane kernel calls the AVX2 log: compile it with AVX2 enabled (-mavx512f implies it in GCC and Clang)"
#endif
// AVX-512, 8 lanes: glibc's AVX-512 sin, cos and exp, and the AVX2 log on each half, so
// that the 8-lane kernel gives the 4-lane kernel's bits and a result regenerates bit for
// bit on every machine with AVX2 whether or not it has AVX-512 (the kernels' own
// arithmetic is the same at every width). glibc's AVX-512 and AVX2 sin, cos and exp gave
// the same bits on 5e7 random arguments per function and range (exp on [-745, 710], sin and
// cos on [-1e5, 1e5]); its AVX-512 log differs from the AVX2 log in the last bit for 0.27 %
// of arguments in (1e-3, 1e3), enough for a chattering trajectory to grow into another
// tuned optimum (tests/bench/libmvec_width_agreement.cpp, docs/batch-backend.md "Vector width").
SMCTUNE_LIBMVEC_FUNCTION(__m512d, _ZGVeN8v_, sin)
SMCTUNE_LIBMVEC_FUNCTION(__m512d, _ZGVeN8v_, cos)
SMCTUNE_LIBMVEC_FUNCTION(__m512d, _ZGVeN8v_, exp)
namespace smctune::vector_math_detail {
static inline __m512d log(__m512d x) {
  const __m256d low = _ZGVdN4v_log(_mm512_castpd512_pd256(x));
  const __m256d high = _ZGVdN4v_log(_mm512_extractf64x4_pd(x, 1));
  return _mm512_insertf64x4(_mm512_zextpd256_pd512(low), high, 1);
}
}  // namespace smctune::vector_math_detail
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
