// Do glibc's AVX-512 and AVX2 libmvec variants give the same bits? util/vector_math.hpp
// relies on the answer: the 8-lane kernel calls the AVX-512 sin, cos and exp (which agree
// with AVX2 on every argument tried here) and the AVX2 log on each half (the AVX-512 log
// does not agree), so widths 8 and 4 give the same results (docs/batch-backend.md
// "Vector width"). Not part of the build (it needs an AVX-512 CPU):
//
//   g++ -O2 -std=c++20 -mavx512f -mavx512dq -mavx2 -mfma \
//       tests/bench/libmvec_width_agreement.cpp -o /tmp/libmvec_width_agreement -lmvec -lm
//   /tmp/libmvec_width_agreement
//
// Prints, per function and argument range, how many of 5e7 random arguments (xorshift64,
// fixed seed; uniform, or log-uniform for log) give different bits at the two widths.
#include <immintrin.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>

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

constexpr long arguments = 50'000'000;

template <class F8, class F4>
long differing(F8 wide, F4 narrow, double lo, double hi, bool log_uniform) {
  std::uint64_t state = 88172645463325252ull;
  long count = 0;
  alignas(64) double x[8], r8[8], r4[8];
  for (long i = 0; i < arguments; i += 8) {
    for (double& v : x) {
      state ^= state << 13;
      state ^= state >> 7;
      state ^= state << 17;
      const double u = static_cast<double>(state >> 11) * 0x1p-53;
      v = log_uniform ? std::exp(std::log(lo) + u * (std::log(hi) - std::log(lo))) : lo + u * (hi - lo);
    }
    _mm512_store_pd(r8, wide(_mm512_load_pd(x)));
    _mm256_store_pd(r4, narrow(_mm256_load_pd(x)));
    _mm256_store_pd(r4 + 4, narrow(_mm256_load_pd(x + 4)));
    for (int j = 0; j < 8; ++j) count += std::memcmp(r8 + j, r4 + j, sizeof(double)) != 0;
  }
  return count;
}

}  // namespace

int main() {
  std::printf("arguments per row: %ld\n", arguments);
  std::printf("exp on [-50, 50]        %ld differ\n", differing(_ZGVeN8v_exp, _ZGVdN4v_exp, -50, 50, false));
  std::printf("exp on [-745, 710]      %ld differ\n", differing(_ZGVeN8v_exp, _ZGVdN4v_exp, -745, 710, false));
  std::printf("sin on [-100, 100]      %ld differ\n", differing(_ZGVeN8v_sin, _ZGVdN4v_sin, -100, 100, false));
  std::printf("sin on [-1e5, 1e5]      %ld differ\n", differing(_ZGVeN8v_sin, _ZGVdN4v_sin, -1e5, 1e5, false));
  std::printf("cos on [-100, 100]      %ld differ\n", differing(_ZGVeN8v_cos, _ZGVdN4v_cos, -100, 100, false));
  std::printf("cos on [-1e5, 1e5]      %ld differ\n", differing(_ZGVeN8v_cos, _ZGVdN4v_cos, -1e5, 1e5, false));
  std::printf("log on (1e-300, 1e300)  %ld differ\n", differing(_ZGVeN8v_log, _ZGVdN4v_log, 1e-300, 1e300, true));
  std::printf("log on (1e-3, 1e3)      %ld differ\n", differing(_ZGVeN8v_log, _ZGVdN4v_log, 1e-3, 1e3, true));
}
