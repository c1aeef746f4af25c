// Per-element cost of the batch backend's transcendental functions at 8 lanes (AVX-512):
// libm (scalar), xsimd 8.1, glibc's libmvec (its AVX-512 variants, and the AVX2 variant on
// each half, which util/vector_math.hpp uses) and, when its
// header is installed (Debian libsleef-dev), SLEEF. The figures of docs/batch-backend.md
// "Vector maths" come from this program. Not part of the build (it needs an AVX-512 CPU):
//
//   g++ -O2 -std=c++20 -mavx512f -mavx512dq -mavx512bw -mavx512vl -mfma -mavx2 \
//       tests/bench/vector_math_bench.cpp -o /tmp/vector_math_bench -lmvec -lm [-lsleef]
//   /tmp/vector_math_bench
//
// Throughput over 4096 independent arguments, best of 30 passes, nanoseconds per element.
// The check sums keep the compiler from dropping the work and let the variants be compared.
#include <immintrin.h>
#include <xsimd/xsimd.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#if __has_include(<sleef.h>)
#include <sleef.h>
#define WITH_SLEEF 1
#endif

extern "C" {
__m512d _ZGVeN8v_exp(__m512d);
__m512d _ZGVeN8v_log(__m512d);
__m512d _ZGVeN8v_sin(__m512d);
__m512d _ZGVeN8v_cos(__m512d);
__m256d _ZGVdN4v_exp(__m256d);
__m256d _ZGVdN4v_log(__m256d);
__m256d _ZGVdN4v_sin(__m256d);
__m256d _ZGVdN4v_cos(__m256d);
}

namespace {

// What util/vector_math.hpp does at 8 lanes: each half through the AVX2 variant.
template <class F4>
__m512d halves(F4 f, __m512d x) {
  const __m256d low = f(_mm512_castpd512_pd256(x));
  const __m256d high = f(_mm512_extractf64x4_pd(x, 1));
  return _mm512_insertf64x4(_mm512_zextpd256_pd512(low), high, 1);
}

using B = xsimd::batch<double, xsimd::avx512bw>;
constexpr int n = 4096;
alignas(64) double in[n], out[n];

template <class F>
void vector_case(const char* name, F f) {
  double best = 1e9;
  for (int r = 0; r < 30; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < n; i += 8) _mm512_store_pd(out + i, f(_mm512_load_pd(in + i)));
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  double sum = 0;
  for (double v : out) sum += v;
  std::printf("%-24s %6.2f ns/element  (check sum %.10g)\n", name, best / n * 1e9, sum);
}

template <class F>
void scalar_case(const char* name, F f) {
  double best = 1e9;
  for (int r = 0; r < 30; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < n; ++i) out[i] = f(in[i]);
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  double sum = 0;
  for (double v : out) sum += v;
  std::printf("%-24s %6.2f ns/element  (check sum %.10g)\n", name, best / n * 1e9, sum);
}

}  // namespace

int main() {
  for (const double hi : {1.5, 100.0}) {
    for (int i = 0; i < n; ++i) in[i] = 0.001 + hi * (i * 0.618034 - static_cast<int>(i * 0.618034));
    std::printf("--- arguments in (0, %g]\n", hi);
    scalar_case("libm exp", [](double x) { return std::exp(0.01 * x); });
    vector_case("xsimd exp", [](__m512d x) { return static_cast<__m512d>(xsimd::exp(0.01 * B(x))); });
    vector_case("libmvec exp", [](__m512d x) { return _ZGVeN8v_exp(_mm512_mul_pd(_mm512_set1_pd(0.01), x)); });
    vector_case("libmvec exp 2x AVX2", [](__m512d x) { return halves(_ZGVdN4v_exp, _mm512_mul_pd(_mm512_set1_pd(0.01), x)); });
#ifdef WITH_SLEEF
    vector_case("sleef exp u10", [](__m512d x) { return Sleef_expd8_u10avx512f(_mm512_mul_pd(_mm512_set1_pd(0.01), x)); });
#endif
    scalar_case("libm log", [](double x) { return std::log(x); });
    vector_case("xsimd log", [](__m512d x) { return static_cast<__m512d>(xsimd::log(B(x))); });
    vector_case("libmvec log", [](__m512d x) { return _ZGVeN8v_log(x); });
    vector_case("libmvec log 2x AVX2", [](__m512d x) { return halves(_ZGVdN4v_log, x); });
#ifdef WITH_SLEEF
    vector_case("sleef log u10", [](__m512d x) { return Sleef_logd8_u10avx512f(x); });
#endif
    scalar_case("libm sin + cos", [](double x) { return std::sin(x) + std::cos(x); });
    vector_case("xsimd sincos", [](__m512d x) {
      const auto sc = xsimd::sincos(B(x));
      return static_cast<__m512d>(sc.first + sc.second);
    });
    vector_case("libmvec sin + cos", [](__m512d x) { return _mm512_add_pd(_ZGVeN8v_sin(x), _ZGVeN8v_cos(x)); });
    vector_case("libmvec sin+cos 2x AVX2", [](__m512d x) {
      return _mm512_add_pd(halves(_ZGVdN4v_sin, x), halves(_ZGVdN4v_cos, x));
    });
#ifdef WITH_SLEEF
    vector_case("sleef sincos u10", [](__m512d x) {
      const Sleef___m512d_2 sc = Sleef_sincosd8_u10avx512f(x);
      return _mm512_add_pd(sc.x, sc.y);
    });
#endif
    vector_case("xsimd sin", [](__m512d x) { return static_cast<__m512d>(xsimd::sin(B(x))); });
    vector_case("libmvec sin", [](__m512d x) { return _ZGVeN8v_sin(x); });
    vector_case("libmvec sin 2x AVX2", [](__m512d x) { return halves(_ZGVdN4v_sin, x); });
  }
}
